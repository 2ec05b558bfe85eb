#pragma once
// A clutter experiment's run folder (docs/clutter.md): rounds spread over worker processes (each
// with its own renderer and detectors), a round's attempts and then its row appended and flushed,
// so a run killed at any moment and rerun with --resume ends with every round exactly once (the
// attempts of an unfinished round are dropped and the round is run again from its seed). Shards
// take every N-th round. Beside the rows: summary.json (the usual summary over executed attempts,
// so `check --baseline` and `check --compare` test the grasp success rate, plus a `clutter` block
// with GSR and DR per detector), report.html and a strip per round.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/experiment_file.h"
#include "runner/clutter/clutter_record.h"
#include "runner/runs/experiment_run.h"

namespace nasgrasp {

struct ClutterRun {
  std::vector<ClutterRoundRecord> rounds;      ///< finished rounds, by index
  std::vector<ClutterAttemptRecord> attempts;  ///< their attempts, by (round, step)
};

/// RunExperiment for an experiment with `clutter:`; returns the executed attempts as trials.
/// @throws what RunExperiment throws.
std::vector<TrialRecord> RunClutterExperiment(const Experiment& experiment, const RunOptions& options);

/// rounds.csv and attempts.csv of a run folder (and any unmerged worker parts): finished rounds
/// only. @throws std::runtime_error naming a malformed file.
ClutterRun ReadClutterRun(const std::string& dir);

/// Whether a run folder holds a clutter run (rounds.csv, or worker parts of one).
bool IsClutterRunFolder(const std::string& dir);

/// The executed attempts as trials, `object` set to the scenario (so that the summary's
/// per-object counts are the detector's GSR).
std::vector<TrialRecord> AttemptTrials(const ClutterRun& run, const std::string& scenario);

/// Summarize over AttemptTrials, plus "clutter": per detector rounds, placed, cleared, attempts,
/// GSR and DR with Wilson 95 % intervals, their mean and standard deviation over seeds, how rounds
/// ended, failures by reason and the mean seconds per round.
nlohmann::json SummarizeClutter(const ClutterRun& run, const std::string& name, const std::string& scenario);

/// rounds.csv, attempts.csv, summary.json and report.html (the GSR/DR table, failures by reason
/// with strips of the three commonest, then up to `max_strips` round strips).
void WriteClutterOutputs(const std::string& dir, const ClutterRun& run, const std::string& name,
                         const std::string& scenario, int max_strips);

}  // namespace nasgrasp
