#pragma once
// What every run folder holds besides its rows, for trial and clutter experiments alike: the
// log, the resolved experiment (experiment.yaml) and the provenance (provenance.json), each
// checked against what a folder already holds before a run resumes in it.

#include <filesystem>
#include <string>

#include "experiments/experiment_file.h"
#include "runner/runs/experiment_run.h"

namespace nasgrasp {

/// Appends a line to <dir>/log.txt durably. @throws std::runtime_error naming the file.
void AppendLog(const std::filesystem::path& dir, const std::string& line);

/// Refuses a folder that holds another experiment's results (`have_rows`: it holds some);
/// records this experiment's resolved YAML otherwise. @throws std::runtime_error naming each
/// field that differs.
void CheckAndRecordExperiment(const Experiment& experiment, const std::filesystem::path& dir, bool have_rows);

/// Refuses to resume rows made by another build, other detector files or another shard; records
/// this run's provenance otherwise (`shard_items`: trials or rounds in this shard).
void CheckAndRecordProvenance(const Experiment& experiment, const RunOptions& options, int shard_items,
                              const std::filesystem::path& dir, bool have_rows);

/// @throws std::invalid_argument for --jobs < 1 or a shard outside 0 <= I < N.
void CheckOptions(const RunOptions& options);

}  // namespace nasgrasp
