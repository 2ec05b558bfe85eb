#include "runner/experiment_run.h"

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/worker_processes.h"
#include "common/file_lock.h"
#include "runner/report.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

void WriteTrialsCsv(const fs::path& dir, const std::vector<TrialRecord>& records) {
  std::string text = TrialCsvHeader() + "\n";
  for (const auto& r : records) text += TrialCsvRow(r) + "\n";
  WriteFileAtomically((dir / "trials.csv").string(), text);
}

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

// Refuses a folder that holds another experiment's trials; records this experiment otherwise.
void CheckAndRecordExperiment(const Experiment& experiment, const fs::path& dir, bool have_trials) {
  const fs::path resolved_path = dir / "experiment.yaml";
  if (have_trials && fs::exists(resolved_path)) {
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

std::vector<TrialSpec> TrialsToDo(const Experiment& experiment, const RunOptions& options,
                                  const std::vector<TrialRecord>& existing, int* shard_total) {
  std::map<int, bool> done;
  for (const auto& r : existing) done[r.index] = true;
  std::vector<TrialSpec> todo;
  *shard_total = 0;
  for (const auto& t : PlanTrials(experiment)) {
    if (t.index % options.shards != options.shard) continue;
    ++*shard_total;
    if (!done.count(t.index)) todo.push_back(t);
  }
  return todo;
}

void CheckOptions(const RunOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw std::invalid_argument("--shard must be I/N with 0 <= I < N");
  }
}

// The trials of `todo` on `jobs` worker processes; returns false when a worker died.
bool RunTrialsInWorkers(const Experiment& experiment, const RunOptions& options, const fs::path& dir,
                        const std::vector<TrialSpec>& todo, int jobs, int shard_total) {
  const bool want_strips = experiment.outputs.strips != "none";
  const fs::path strips = dir / "strips";
  if (want_strips) fs::create_directories(strips);
  auto work = [&](int k) {
    if (jobs > 1) torch::set_num_threads(1);  // one core per worker
    TrialWorker worker(experiment);
    char name[64];
    std::snprintf(name, sizeof(name), "s%d_w%d.csv", options.shard, k);
    const std::string part_path = (dir / "parts" / name).string();
    std::FILE* part = std::fopen(part_path.c_str(), "a");
    if (part == nullptr) throw std::runtime_error(part_path + ": cannot open");
    for (std::size_t i = k; i < todo.size(); i += jobs) {
      const TrialRecord r = worker.Run(todo[i], want_strips ? strips.string() : "");
      AppendDurably(part, TrialCsvRow(r) + "\n", part_path);
    }
    std::fclose(part);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int already = shard_total - static_cast<int>(todo.size());
  auto poll = [&] {
    if (!options.progress) return;
    const auto rows = ReadRunTrials(dir.string());
    int successes = 0;
    for (const auto& r : rows) successes += r.success;
    const int now_done = static_cast<int>(rows.size());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (now_done - already) / std::max(1e-9, elapsed);
    std::fprintf(stderr, "\rtrials %d/%d  success %.1f%%  %.2f trials/s  left %s   ", now_done, shard_total,
                 now_done > 0 ? 100.0 * successes / now_done : 0.0, rate,
                 rate > 0 ? FormatDuration((shard_total - now_done) / rate).c_str() : "?");
  };
  const bool ok = todo.empty() || RunInWorkerProcesses(jobs, work, poll, 500);
  if (options.progress) std::fprintf(stderr, "\n");
  return ok;
}

}  // namespace

std::vector<TrialRecord> ReadRunTrials(const std::string& dir) {
  std::map<int, TrialRecord> rows;
  if (fs::exists(fs::path(dir) / "trials.csv")) ReadTrialRows((fs::path(dir) / "trials.csv").string(), &rows);
  if (fs::is_directory(fs::path(dir) / "parts")) {
    std::vector<fs::path> parts;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "parts")) parts.push_back(e.path());
    std::sort(parts.begin(), parts.end());
    for (const auto& p : parts) ReadTrialRows(p.string(), &rows);
  }
  std::vector<TrialRecord> out;
  for (auto& [index, r] : rows) out.push_back(std::move(r));
  return out;
}

std::vector<TrialRecord> RunExperiment(const Experiment& experiment, const RunOptions& options) {
  CheckOptions(options);
  const fs::path dir = options.out_dir;
  fs::create_directories(dir / "parts");
  const FolderLock lock(dir.string());
  const std::vector<TrialRecord> existing = ReadRunTrials(dir.string());
  if (!existing.empty() && !options.resume) {
    throw std::runtime_error(dir.string() + " already holds " + std::to_string(existing.size()) +
                             " trials: use --resume to continue, or another --out");
  }
  CheckAndRecordExperiment(experiment, dir, !existing.empty());
  int shard_total = 0;
  const std::vector<TrialSpec> todo = TrialsToDo(experiment, options, existing, &shard_total);
  AppendLog(dir, "run " + experiment.name + ": " + std::to_string(shard_total) + " trials in this shard, " +
                     std::to_string(shard_total - todo.size()) + " already done, jobs " + std::to_string(options.jobs));
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  const bool ok = RunTrialsInWorkers(experiment, options, dir, todo, jobs, shard_total);
  const std::vector<TrialRecord> records = ReadRunTrials(dir.string());
  // The parts go only once trials.csv holds every row they hold (a full disk keeps them).
  WriteTrialsCsv(dir, records);
  fs::remove_all(dir / "parts");
  if (!ok) {
    throw std::runtime_error("a worker failed (see above); the " + std::to_string(records.size()) +
                             " finished trials are kept: rerun with --resume");
  }
  WriteRunOutputs(dir.string(), records, experiment.name, experiment.outputs.max_strips);
  AppendLog(dir, "done: " + std::to_string(records.size()) + " trials");
  return records;
}

std::vector<TrialRecord> MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::map<int, TrialRecord> merged;
  std::string name;
  for (const auto& d : dirs) {
    if (!fs::exists(fs::path(d) / "trials.csv")) throw std::runtime_error(d + ": no trials.csv");
    for (auto& r : ReadRunTrials(d)) {
      auto found = merged.find(r.index);
      if (found != merged.end()) {
        const bool same = found->second.success == r.success && found->second.reason == r.reason &&
                          found->second.object == r.object && found->second.detector == r.detector;
        if (!same) throw std::runtime_error(d + ": trial " + std::to_string(r.index) + " disagrees with another shard");
        continue;
      }
      merged.emplace(r.index, std::move(r));
    }
    if (name.empty() && fs::exists(fs::path(d) / "experiment.yaml")) {
      name = LoadExperiment((fs::path(d) / "experiment.yaml").string()).name;
      fs::create_directories(out_dir);
      if (fs::path(d) != fs::path(out_dir)) fs::copy_file(fs::path(d) / "experiment.yaml", fs::path(out_dir) / "experiment.yaml", fs::copy_options::overwrite_existing);
    }
  }
  fs::create_directories(out_dir);
  std::vector<TrialRecord> records;
  for (auto& [index, r] : merged) records.push_back(std::move(r));
  WriteTrialsCsv(out_dir, records);
  WriteRunOutputs(out_dir, records, name.empty() ? "merged" : name);
  return records;
}

}  // namespace nasgrasp
