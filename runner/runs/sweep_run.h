#pragma once
// A sweep's run folder (experiments/experiment_sweep.h): OUT/sweep.json names the field and its
// values, OUT/values/NN is the run folder of value NN (resumable, shardable and mergeable like any
// run), and from them OUT/trials.csv (a `value` column first), OUT/sweep.csv (success per value
// and detector, with Wilson intervals), OUT/sweep.png and OUT/tolerance.csv (per detector, the
// first value at which success falls below 90 % of the first value's: the first value is the
// nominal one).

#include <string>
#include <vector>

#include "experiments/experiment_sweep.h"
#include "runner/runs/experiment_run.h"

namespace nasgrasp {

/// Runs (the rest of) every value of the sweep in the experiment file `path` into
/// options.out_dir, then writes the sweep's outputs. @throws std::runtime_error when the folder
/// holds another sweep, or as RunExperiment for a value's folder.
void RunSweep(const std::string& path, const Sweep& sweep, const RunOptions& options);

/// The value folders of `out_dir` (values/NN, in order).
std::vector<std::string> SweepValueFolders(const std::string& out_dir, const Sweep& sweep);

/// OUT/sweep.json's sweep. @throws std::runtime_error naming the file when it is missing or malformed.
Sweep ReadSweepJson(const std::string& out_dir);

/// Writes sweep.json, trials.csv, sweep.csv and sweep.png of `out_dir` from its value folders.
/// @throws std::runtime_error naming a value folder without a finished run.
void WriteSweepOutputs(const std::string& out_dir, const Sweep& sweep);

/// Merges sweep shards: value NN of every folder into OUT/values/NN (MergeRuns), then the outputs.
/// @throws std::runtime_error naming folders of different sweeps, or as MergeRuns.
void MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace nasgrasp
