#include "runner/runs/clutter_run.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "common/atomic_file.h"
#include "common/file_lock.h"
#include "common/progress_line.h"
#include "common/text_format.h"
#include "common/worker_processes.h"
#include "runner/clutter/clutter_round.h"
#include "runner/runs/run_folder.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> Parts(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> parts;
  if (!fs::is_directory(dir / "parts")) return parts;
  for (const auto& e : fs::directory_iterator(dir / "parts")) {
    const std::string name = e.path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      parts.push_back(e.path());
    }
  }
  std::sort(parts.begin(), parts.end());
  return parts;
}

std::vector<ClutterRoundSpec> RoundsToDo(const Experiment& experiment, const RunOptions& options, const ClutterRun& done,
                                         int* shard_total) {
  std::map<int, bool> finished;
  for (const auto& r : done.rounds) finished[r.index] = true;
  std::vector<ClutterRoundSpec> todo;
  *shard_total = 0;
  for (const auto& spec : PlanClutterRounds(experiment)) {
    if (spec.index % options.shards != options.shard) continue;
    ++*shard_total;
    if (!finished.count(spec.index)) todo.push_back(spec);
  }
  return todo;
}

// The rounds of `todo` on `jobs` worker processes; returns false when a worker died.
bool RunRoundsInWorkers(const Experiment& experiment, const RunOptions& options, const fs::path& dir,
                        const std::vector<ClutterRoundSpec>& todo, int jobs, int shard_total) {
  const bool want_strips = experiment.outputs.strips != "none";
  if (want_strips) fs::create_directories(dir / "strips");
  auto work = [&](int k) {
    if (jobs > 1) torch::set_num_threads(1);  // one core per worker
    ClutterWorker worker(experiment);
    char stem[64];
    std::snprintf(stem, sizeof(stem), "s%d_w%d", options.shard, k);
    const std::string attempts_path = (dir / "parts" / (std::string(stem) + "_attempts.csv")).string();
    const std::string rounds_path = (dir / "parts" / (std::string(stem) + "_rounds.csv")).string();
    std::FILE* attempts = std::fopen(attempts_path.c_str(), "a");
    std::FILE* rounds = std::fopen(rounds_path.c_str(), "a");
    if (attempts == nullptr || rounds == nullptr) throw std::runtime_error(attempts_path + ": cannot open");
    for (std::size_t i = k; i < todo.size(); i += jobs) {
      const ClutterRoundResult r = worker.Run(todo[i], want_strips ? (dir / "strips").string() : "");
      std::string rows;
      for (const auto& a : r.attempts) rows += AttemptCsvRow(a) + "\n";
      AppendDurably(attempts, rows, attempts_path);
      AppendDurably(rounds, RoundCsvRow(r.round) + "\n", rounds_path);  // the round is done only now
    }
    std::fclose(attempts);
    std::fclose(rounds);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int already = shard_total - static_cast<int>(todo.size());
  ProgressLine progress(shard_total, options.progress);
  auto poll = [&] {
    if (!options.progress) return;
    const ClutterRun run = ReadClutterRun(dir.string());
    int cleared = 0, placed = 0, attempts = 0;
    for (const auto& r : run.rounds) cleared += r.cleared, placed += r.placed, attempts += r.attempts;
    const int now_done = static_cast<int>(run.rounds.size());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = (now_done - already) / std::max(1e-9, elapsed);
    progress.Update(now_done, "rounds " + std::to_string(now_done) + "/" + std::to_string(shard_total) + "  GSR " +
                                  FormatFixed(attempts > 0 ? 100.0 * cleared / attempts : 0.0, 1) + "%  DR " +
                                  FormatFixed(placed > 0 ? 100.0 * cleared / placed : 0.0, 1) + "%  " +
                                  FormatFixed(rate, 2) + " rounds/s  left " +
                                  (rate > 0 ? FormatDuration((shard_total - now_done) / rate) : "?"));
  };
  const bool ok = todo.empty() || RunInWorkerProcesses(jobs, work, poll, 500);
  progress.Finish();
  return ok;
}

}  // namespace

bool IsClutterRunFolder(const std::string& dir) {
  return fs::exists(fs::path(dir) / "rounds.csv") || !Parts(dir, "_rounds.csv").empty();
}

ClutterRun ReadClutterRun(const std::string& dir_text) {
  const fs::path dir = dir_text;
  std::map<int, ClutterRoundRecord> rounds;
  std::map<std::pair<int, int>, ClutterAttemptRecord> attempts;
  if (fs::exists(dir / "rounds.csv")) ReadRoundRows((dir / "rounds.csv").string(), &rounds);
  for (const auto& p : Parts(dir, "_rounds.csv")) ReadRoundRows(p.string(), &rounds);
  if (fs::exists(dir / "attempts.csv")) ReadAttemptRows((dir / "attempts.csv").string(), &attempts);
  for (const auto& p : Parts(dir, "_attempts.csv")) ReadAttemptRows(p.string(), &attempts);
  ClutterRun run;
  for (auto& [index, r] : rounds) run.rounds.push_back(std::move(r));
  for (auto& [key, a] : attempts) {
    if (rounds.count(key.first)) run.attempts.push_back(std::move(a));  // an unfinished round's are dropped
  }
  return run;
}

std::vector<TrialRecord> RunClutterExperiment(const Experiment& experiment, const RunOptions& options) {
  CheckOptions(options);
  CheckDetectorsLoad(experiment.detectors, experiment.crop_size, experiment.trial.robot.gripper.stroke_m);
  const fs::path dir = options.out_dir;
  fs::create_directories(dir / "parts");
  const FolderLock lock(dir.string());
  const ClutterRun existing = ReadClutterRun(dir.string());
  if (!existing.rounds.empty() && !options.resume) {
    throw std::runtime_error(dir.string() + " already holds " + std::to_string(existing.rounds.size()) +
                             " rounds: use --resume to continue, or another --out");
  }
  CheckAndRecordExperiment(experiment, dir, !existing.rounds.empty());
  int shard_total = 0;
  const std::vector<ClutterRoundSpec> todo = RoundsToDo(experiment, options, existing, &shard_total);
  CheckAndRecordProvenance(experiment, options, shard_total, dir, !existing.rounds.empty());
  // The finished rounds move out of the parts before new rows are appended: a row a kill cut
  // off, and the attempts of the round it interrupted, are gone.
  WriteRoundsCsv((dir / "rounds.csv").string(), existing.rounds);
  WriteAttemptsCsv((dir / "attempts.csv").string(), existing.attempts);
  fs::remove_all(dir / "parts");
  fs::create_directories(dir / "parts");
  AppendLog(dir, "run " + experiment.name + ": " + std::to_string(shard_total) + " clutter rounds in this shard, " +
                     std::to_string(shard_total - todo.size()) + " already done, jobs " + std::to_string(options.jobs));
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  const bool ok = RunRoundsInWorkers(experiment, options, dir, todo, jobs, shard_total);
  const ClutterRun run = ReadClutterRun(dir.string());
  // The parts go only once the files hold every row they hold (a full disk keeps them).
  WriteRoundsCsv((dir / "rounds.csv").string(), run.rounds);
  WriteAttemptsCsv((dir / "attempts.csv").string(), run.attempts);
  fs::remove_all(dir / "parts");
  if (!ok) {
    throw std::runtime_error("a worker failed (see above); the " + std::to_string(run.rounds.size()) +
                             " finished rounds are kept: rerun with --resume");
  }
  const std::string& scenario = experiment.clutter->scene.kind;
  WriteClutterOutputs(dir.string(), run, experiment.name, scenario, experiment.outputs.max_strips);
  AppendLog(dir, "done: " + std::to_string(run.rounds.size()) + " rounds, " + std::to_string(run.attempts.size()) +
                     " attempts");
  return AttemptTrials(run, scenario);
}

}  // namespace nasgrasp
