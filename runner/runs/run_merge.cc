// MergeRuns (runner/runs/experiment_run.h): shard folders combined into one run, from any checkout or
// machine. A shard is identified by its provenance.json (shard I/N, its trial count, the build's
// versions, the detector files' hashes) and its experiment.yaml with paths reduced to file names.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "common/atomic_file.h"
#include "runner/runs/clutter_run.h"
#include "runner/runs/experiment_run.h"
#include "runner/runs/report.h"
#include "runner/runs/run_identity.h"
#include "runner/runs/run_provenance.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

struct Shard {
  std::string dir;
  RunProvenance provenance;
  std::string experiment;  ///< experiment.yaml, folders stripped
  std::string name;
  std::vector<TrialRecord> trials;
  bool clutter = false;
  ClutterRun rounds;  ///< a clutter run's rounds and attempts
  int items() const { return clutter ? static_cast<int>(rounds.rounds.size()) : static_cast<int>(trials.size()); }
};

Shard ReadShard(const std::string& dir) {
  Shard s;
  s.dir = dir;
  s.clutter = IsClutterRunFolder(dir);
  for (const char* file : {s.clutter ? "rounds.csv" : "trials.csv", "provenance.json", "experiment.yaml"}) {
    if (!fs::exists(fs::path(dir) / file)) throw std::runtime_error(dir + ": no " + file + " (not a finished run folder)");
  }
  s.provenance = ReadProvenance((fs::path(dir) / "provenance.json").string());
  const std::string yaml_path = (fs::path(dir) / "experiment.yaml").string();
  // Shards compare by name where paths differ (the detector files by hash in provenance.json).
  s.experiment = PortableExperimentYaml(yaml_path, true);
  try {
    s.name = YAML::Load(s.experiment)["name"].as<std::string>("merged");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": name: " + e.what());
  }
  if (s.clutter) s.rounds = ReadClutterRun(dir);
  else s.trials = ReadRunTrials(dir);
  return s;
}

// Every problem of the set, one per line: other experiments or builds, duplicates, gaps, rows missing.
std::vector<std::string> ShardProblems(const std::vector<Shard>& shards) {
  std::vector<std::string> problems;
  const Shard& first = shards.front();
  const int n = first.provenance.shards;
  std::map<int, std::string> seen;
  for (const Shard& s : shards) {
    const RunProvenance& p = s.provenance;
    const std::string label = s.dir + " (shard " + std::to_string(p.shard) + "/" + std::to_string(p.shards) + ")";
    if (p.shards != n) problems.push_back(label + ": split into " + std::to_string(p.shards) + ", " + first.dir +
                                          " into " + std::to_string(n));
    if (s.experiment != first.experiment) problems.push_back(label + ": another experiment than " + first.dir);
    for (const auto& d : ProvenanceDifferences(first.provenance, p, false)) {
      problems.push_back(label + ": differs from " + first.dir + ": " + d);
    }
    const auto [where, fresh] = seen.emplace(p.shard, s.dir);
    if (!fresh) problems.push_back(label + ": the same shard as " + where->second);
    const char* unit = s.clutter ? " rounds" : " trials";
    if (s.items() != p.shard_trials) {
      problems.push_back(label + ": holds " + std::to_string(s.items()) + " of its " + std::to_string(p.shard_trials) +
                         unit + " (finish it with run --resume)");
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!seen.count(i)) problems.push_back("shard " + std::to_string(i) + "/" + std::to_string(n) + " is missing");
  }
  return problems;
}

// The run folder's experiment.yaml and provenance.json for the whole of `shards`, `items` in all.
void WriteMergedIdentity(const std::vector<Shard>& shards, const std::string& out_dir, int items) {
  fs::create_directories(out_dir);
  const fs::path first = shards.front().dir;
  if (!fs::equivalent(first, out_dir)) {
    fs::copy_file(first / "experiment.yaml", fs::path(out_dir) / "experiment.yaml", fs::copy_options::overwrite_existing);
  }
  RunProvenance whole = shards.front().provenance;
  whole.shard = 0;
  whole.shards = 1;
  whole.shard_trials = items;
  WriteFileAtomically((fs::path(out_dir) / "provenance.json").string(), ProvenanceJson(whole));
}

std::vector<TrialRecord> MergeClutterShards(std::vector<Shard>& shards, const std::string& out_dir) {
  std::map<int, ClutterRoundRecord> rounds;
  ClutterRun merged;
  for (Shard& s : shards) {
    for (auto& r : s.rounds.rounds) {
      if (!rounds.emplace(r.index, r).second) {
        throw std::runtime_error(s.dir + ": round " + std::to_string(r.index) + " is in two shards");
      }
    }
    merged.attempts.insert(merged.attempts.end(), s.rounds.attempts.begin(), s.rounds.attempts.end());
  }
  for (auto& [index, r] : rounds) merged.rounds.push_back(std::move(r));
  std::sort(merged.attempts.begin(), merged.attempts.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.round, a.step) < std::make_pair(b.round, b.step);
  });
  WriteMergedIdentity(shards, out_dir, static_cast<int>(merged.rounds.size()));
  const Experiment experiment = LoadExperiment((fs::path(out_dir) / "experiment.yaml").string());
  WriteRoundsCsv((fs::path(out_dir) / "rounds.csv").string(), merged.rounds);
  WriteAttemptsCsv((fs::path(out_dir) / "attempts.csv").string(), merged.attempts);
  WriteClutterOutputs(out_dir, merged, shards.front().name, experiment.clutter->scene.kind, experiment.outputs.max_strips);
  return AttemptTrials(merged, experiment.clutter->scene.kind);
}

}  // namespace

std::vector<TrialRecord> MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::invalid_argument("merge: no run folders given");
  std::vector<Shard> shards;
  for (const auto& d : dirs) shards.push_back(ReadShard(d));
  const auto problems = ShardProblems(shards);
  if (!problems.empty()) {
    std::string message = "merge: the folders are not one complete set of shards:";
    for (const auto& p : problems) message += "\n  " + p;
    throw std::runtime_error(message);
  }
  if (shards.front().clutter) return MergeClutterShards(shards, out_dir);
  std::map<int, TrialRecord> merged;
  for (Shard& s : shards) {
    for (auto& r : s.trials) {
      if (merged.count(r.index)) throw std::runtime_error(s.dir + ": trial " + std::to_string(r.index) + " is in two shards");
      merged.emplace(r.index, std::move(r));
    }
  }
  WriteMergedIdentity(shards, out_dir, static_cast<int>(merged.size()));
  std::vector<TrialRecord> records;
  for (auto& [index, r] : merged) records.push_back(std::move(r));
  WriteTrialsCsv((fs::path(out_dir) / "trials.csv").string(), records);
  WriteRunOutputs(out_dir, records, shards.front().name);
  return records;
}

}  // namespace nasgrasp
