#include "runner/experiment_run.h"

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "model/worker_processes.h"
#include "runner/report.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// Complete rows of a CSV file (a row cut off by a kill has no newline and is dropped).
void ReadRows(const fs::path& path, std::map<int, TrialRecord>* rows) {
  const std::string text = ReadFile(path);
  std::size_t start = 0;
  int line_number = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    ++line_number;
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty() || line.rfind("index,", 0) == 0) continue;
    TrialRecord r = ParseTrialCsvRow(line, path.string() + ":" + std::to_string(line_number));
    rows->emplace(r.index, std::move(r));
  }
}

void WriteTrialsCsv(const fs::path& dir, const std::vector<TrialRecord>& records) {
  const fs::path tmp = dir / "trials.csv.tmp";
  {
    std::ofstream file(tmp);
    file << TrialCsvHeader() << "\n";
    for (const auto& r : records) file << TrialCsvRow(r) << "\n";
    if (!file) throw std::runtime_error(tmp.string() + ": write failed");
  }
  fs::rename(tmp, dir / "trials.csv");
}


void AppendLog(const fs::path& dir, const std::string& line) {
  std::ofstream(dir / "log.txt", std::ios::app) << line << "\n";
}

}  // namespace

std::vector<TrialRecord> ReadRunTrials(const std::string& dir) {
  std::map<int, TrialRecord> rows;
  if (fs::exists(fs::path(dir) / "trials.csv")) ReadRows(fs::path(dir) / "trials.csv", &rows);
  if (fs::is_directory(fs::path(dir) / "parts")) {
    std::vector<fs::path> parts;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "parts")) parts.push_back(e.path());
    std::sort(parts.begin(), parts.end());
    for (const auto& p : parts) ReadRows(p, &rows);
  }
  std::vector<TrialRecord> out;
  for (auto& [index, r] : rows) out.push_back(std::move(r));
  return out;
}

std::vector<TrialRecord> RunExperiment(const Experiment& experiment, const RunOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("--jobs must be >= 1");
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw std::invalid_argument("--shard must be I/N with 0 <= I < N");
  }
  const fs::path dir = options.out_dir;
  fs::create_directories(dir / "parts");
  const std::string resolved = ResolvedYaml(experiment);
  const fs::path resolved_path = dir / "experiment.yaml";
  std::vector<TrialRecord> existing = ReadRunTrials(dir.string());
  if (!existing.empty() && !options.resume) {
    throw std::runtime_error(dir.string() + " already holds " + std::to_string(existing.size()) +
                             " trials: use --resume to continue, or another --out");
  }
  if (fs::exists(resolved_path) && ReadFile(resolved_path) != resolved && !existing.empty()) {
    throw std::runtime_error(dir.string() + " holds results of a different experiment (experiment.yaml differs)");
  }
  {
    std::ofstream(resolved_path) << resolved;
  }
  std::map<int, bool> done;
  for (const auto& r : existing) done[r.index] = true;
  std::vector<TrialSpec> todo;
  int shard_total = 0;
  for (const auto& t : PlanTrials(experiment)) {
    if (t.index % options.shards != options.shard) continue;
    ++shard_total;
    if (!done.count(t.index)) todo.push_back(t);
  }
  AppendLog(dir, "run " + experiment.name + ": " + std::to_string(shard_total) + " trials in this shard, " +
                     std::to_string(shard_total - todo.size()) + " already done, jobs " + std::to_string(options.jobs));
  const fs::path strips = dir / "strips";
  if (experiment.outputs.strips != "none") fs::create_directories(strips);

  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  auto work = [&](int k) {
    if (jobs > 1) torch::set_num_threads(1);  // one core per worker
    TrialWorker worker(experiment);
    char name[64];
    std::snprintf(name, sizeof(name), "s%d_w%d.csv", options.shard, k);
    FILE* part = std::fopen((dir / "parts" / name).c_str(), "a");
    if (part == nullptr) throw std::runtime_error((dir / "parts" / name).string() + ": cannot open");
    for (std::size_t i = k; i < todo.size(); i += jobs) {
      const TrialRecord r = worker.Run(todo[i], experiment.outputs.strips == "none" ? "" : strips.string());
      AppendDurably(part, TrialCsvRow(r) + "\n");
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
  const bool failed = !todo.empty() && !RunInWorkerProcesses(jobs, work, poll, 500);
  if (options.progress) std::fprintf(stderr, "\n");
  const std::vector<TrialRecord> records = ReadRunTrials(dir.string());
  WriteTrialsCsv(dir, records);
  fs::remove_all(dir / "parts");
  if (failed) throw std::runtime_error("a worker died (see above); the finished trials are kept: rerun with --resume");
  WriteRunOutputs(dir.string(), records, experiment.name);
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
      const std::string yaml = ReadFile(fs::path(d) / "experiment.yaml");
      const auto pos = yaml.find("name: ");
      if (pos != std::string::npos) name = yaml.substr(pos + 6, yaml.find('\n', pos) - pos - 6);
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
