#include "runner/runs/experiment_run.h"

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/worker_processes.h"
#include "common/file_lock.h"
#include "common/progress_line.h"
#include "common/text_format.h"
#include "runner/runs/clutter_run.h"
#include "runner/runs/report.h"
#include "runner/runs/run_folder.h"
#include "runner/runs/run_provenance.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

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
  ProgressLine progress(shard_total, options.progress);
  auto poll = [&] {
    if (!options.progress) return;
    const auto rows = ReadRunTrials(dir.string());
    int successes = 0;
    for (const auto& r : rows) successes += r.success;
    const int now_done = static_cast<int>(rows.size());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (now_done - already) / std::max(1e-9, elapsed);
    progress.Update(now_done, "trials " + std::to_string(now_done) + "/" + std::to_string(shard_total) + "  success " +
                                  FormatFixed(now_done > 0 ? 100.0 * successes / now_done : 0.0, 1) + "%  " +
                                  FormatFixed(rate, 2) + " trials/s  left " +
                                  (rate > 0 ? FormatDuration((shard_total - now_done) / rate) : "?"));
  };
  const bool ok = todo.empty() || RunInWorkerProcesses(jobs, work, poll, 500);
  progress.Finish();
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
  if (experiment.clutter) return RunClutterExperiment(experiment, options);
  CheckOptions(options);
  CheckDetectorsLoad(experiment.detectors, experiment.crop_size, experiment.trial.robot.gripper.stroke_m);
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
  CheckAndRecordProvenance(experiment, options, shard_total, dir, !existing.empty());
  AppendLog(dir, "run " + experiment.name + ": " + std::to_string(shard_total) + " trials in this shard, " +
                     std::to_string(shard_total - todo.size()) + " already done, jobs " + std::to_string(options.jobs));
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  const bool ok = RunTrialsInWorkers(experiment, options, dir, todo, jobs, shard_total);
  const std::vector<TrialRecord> records = ReadRunTrials(dir.string());
  // The parts go only once trials.csv holds every row they hold (a full disk keeps them).
  WriteTrialsCsv((dir / "trials.csv").string(), records);
  fs::remove_all(dir / "parts");
  if (!ok) {
    throw std::runtime_error("a worker failed (see above); the " + std::to_string(records.size()) +
                             " finished trials are kept: rerun with --resume");
  }
  WriteRunOutputs(dir.string(), records, experiment.name, experiment.outputs.max_strips);
  AppendLog(dir, "done: " + std::to_string(records.size()) + " trials");
  return records;
}

}  // namespace nasgrasp
