#pragma once
// Running an experiment into a folder: trials spread over worker processes (each with its own
// world, renderer and detectors), rows appended and flushed trial by trial, so a run killed at
// any moment and rerun with resume ends with every trial exactly once. Shards (I/N) take every
// N-th trial so a cluster scheduler can split a run; `MergeRuns` combines their folders.

#include <string>
#include <vector>

#include "experiments/experiment_file.h"
#include "runner/trials/trial_runner.h"

namespace nasgrasp {

struct RunOptions {
  std::string out_dir;
  int jobs = 1;
  bool resume = false;
  int shard = 0, shards = 1;  ///< this run does the trials with index % shards == shard
  bool progress = true;
};

/// Runs (the rest of) the experiment and writes every output (see WriteRunOutputs).
/// @throws std::runtime_error when the folder holds another experiment's results (without
///   resume: any results), or when a worker process dies.
std::vector<TrialRecord> RunExperiment(const Experiment& experiment, const RunOptions& options);

/// trials.csv of a run folder (and any unmerged worker parts), one record per index.
std::vector<TrialRecord> ReadRunTrials(const std::string& dir);

/// Combines run folders (shards, from any checkout or machine) into `out_dir` (runner/runs/run_merge.cc).
/// @throws std::runtime_error naming every missing, duplicated, unfinished or mismatched shard
///   (another experiment, build version or detector file).
std::vector<TrialRecord> MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace nasgrasp
