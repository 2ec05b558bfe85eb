#include "runner/runs/run_folder.h"

#include <cstdio>
#include <stdexcept>

#include "common/atomic_file.h"
#include "runner/runs/run_provenance.h"

namespace nasgrasp {
namespace fs = std::filesystem;

void AppendLog(const fs::path& dir, const std::string& line) {
  const std::string path = (dir / "log.txt").string();
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr) throw std::runtime_error(path + ": cannot open");
  try {
    AppendDurably(file, line + "\n", path);
  } catch (...) {
    std::fclose(file);
    throw;
  }
  std::fclose(file);
}

void CheckAndRecordExperiment(const Experiment& experiment, const fs::path& dir, bool have_rows) {
  const fs::path resolved_path = dir / "experiment.yaml";
  if (have_rows && fs::exists(resolved_path)) {
    Experiment before;
    try {
      before = LoadExperiment(resolved_path.string());
    } catch (const std::exception& e) {
      throw std::runtime_error(dir.string() + " holds trials of an experiment that no longer loads: " + e.what());
    }
    const auto differences = ExperimentDifferences(before, experiment);
    if (!differences.empty()) {
      std::string message = dir.string() + " holds results of a different experiment; these fields differ (" +
                            resolved_path.string() + " -> " + experiment.path + "):";
      for (const auto& d : differences) message += "\n  " + d;
      throw std::runtime_error(message + "\nuse another --out, or the same experiment to resume");
    }
  }
  WriteFileAtomically(resolved_path.string(), ResolvedYaml(experiment));
}

void CheckAndRecordProvenance(const Experiment& experiment, const RunOptions& options, int shard_items,
                              const fs::path& dir, bool have_rows) {
  const RunProvenance now = CurrentProvenance(experiment, options.shard, options.shards, shard_items);
  const fs::path path = dir / "provenance.json";
  if (have_rows) {
    if (!fs::exists(path)) {
      throw std::runtime_error(dir.string() + " holds trials without " + path.filename().string() +
                               " (from a build that did not record one): its build is unknown; use another --out");
    }
    const auto differences = ProvenanceDifferences(ReadProvenance(path.string()), now);
    if (!differences.empty()) {
      std::string message = dir.string() + " holds trials made by another build, detector file or shard (" +
                            path.string() + " -> now):";
      for (const auto& d : differences) message += "\n  " + d;
      throw std::runtime_error(message + "\nuse another --out (or delete the folder) to run them again");
    }
  }
  WriteFileAtomically(path.string(), ProvenanceJson(now));
}

void CheckOptions(const RunOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw std::invalid_argument("--shard must be I/N with 0 <= I < N");
  }
}

}  // namespace nasgrasp
