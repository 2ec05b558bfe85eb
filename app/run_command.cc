// `nasgrasp run EXPERIMENT.yaml`, `nasgrasp merge DIR...`, `nasgrasp check DIR --baseline FILE`:
// batch grasp experiments (runner/experiment_run.h, runner/report.h).

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "runner/experiment_run.h"
#include "runner/report.h"

namespace nasgrasp::app {
namespace {

struct RunFlags {
  std::string experiment, out, shard;
  int jobs = 1;
  bool resume = false;
};

void PrintSummary(const std::string& dir) {
  nlohmann::json s;
  std::ifstream(dir + "/summary.json") >> s;
  std::printf("%s: %d/%d trials succeeded (%.1f%%, 95%% CI %.1f-%.1f%%)\n", s["name"].get<std::string>().c_str(),
              s["successes"].get<int>(), s["trials"].get<int>(), 100 * s["rate"].get<double>(),
              100 * s["ci95"][0].get<double>(), 100 * s["ci95"][1].get<double>());
  if (s["per_detector"].size() > 1) {
    for (const auto& [d, c] : s["per_detector"].items()) {
      std::printf("  %-14s %d/%d (%.1f%%)\n", d.c_str(), c["successes"].get<int>(), c["trials"].get<int>(),
                  100 * c["rate"].get<double>());
    }
  }
  std::printf("report: %s/report.html\n", dir.c_str());
}

void Run(const RunFlags& f) {
  const Experiment experiment = LoadExperiment(f.experiment);
  RunOptions options;
  options.out_dir = f.out.empty() ? "runs/" + experiment.name : f.out;
  options.jobs = f.jobs;
  options.resume = f.resume;
  if (!f.shard.empty()) {
    const auto slash = f.shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      options.shard = std::stoi(f.shard.substr(0, slash));
      options.shards = std::stoi(f.shard.substr(slash + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--shard: expected I/N (e.g. 0/4), got '" + f.shard + "'");
    }
  }
  const MpiRanks& mpi = CurrentMpiRanks();
  if (mpi.active()) {
    // Each rank runs its share as a shard in its own folder; rank 0 merges them.
    if (!f.shard.empty()) throw std::invalid_argument("--shard cannot be combined with mpirun");
    const std::string top = options.out_dir;
    options.shard = mpi.rank;
    options.shards = mpi.size;
    options.out_dir = top + "/ranks/rank" + std::to_string(mpi.rank);
    options.progress = mpi.rank == 0;
    RunExperiment(experiment, options);
    MpiBarrier();
    if (mpi.rank != 0) return;
    std::vector<std::string> dirs;
    for (int r = 0; r < mpi.size; ++r) dirs.push_back(top + "/ranks/rank" + std::to_string(r));
    MergeRuns(dirs, top);
    PrintSummary(top);
    return;
  }
  RunExperiment(experiment, options);
  PrintSummary(options.out_dir);
}

}  // namespace

void RegisterRunCommand(CLI::App* app) {
  auto f = std::make_shared<RunFlags>();
  auto* run = app->add_subcommand("run", "Run a batch grasp experiment from a YAML file");
  run->add_option("experiment", f->experiment, "Experiment file (docs/experiments.md)")->required();
  run->add_option("--out", f->out, "Run folder (default runs/<name>)");
  run->add_option("--jobs", f->jobs, "Worker processes")->capture_default_str();
  run->add_option("--shard", f->shard, "I/N: run every N-th trial starting at I (combine with merge)");
  run->add_flag("--resume", f->resume, "Continue a run folder: finished trials are kept");
  run->callback([f] { Run(*f); });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto* merge = app->add_subcommand("merge", "Combine the run folders of shards");
  merge->add_option("dirs", *dirs, "Run folders")->required();
  merge->add_option("--out", *merge_out, "Merged run folder")->required();
  merge->callback([dirs, merge_out] {
    MergeRuns(*dirs, *merge_out);
    PrintSummary(*merge_out);
  });

  auto dir = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  auto alpha = std::make_shared<double>(0.05);
  auto* check = app->add_subcommand("check", "Exit 1 when success rates dropped significantly below a baseline");
  check->add_option("dir", *dir, "Run folder")->required();
  check->add_option("--baseline", *baseline, "A summary.json to compare with (results/*.json)")->required();
  check->add_option("--alpha", *alpha, "Significance level (per object: Bonferroni)")->capture_default_str();
  check->callback([dir, baseline, alpha] {
    nlohmann::json now, base;
    std::ifstream now_file(*dir + "/summary.json"), base_file(*baseline);
    if (!now_file) throw std::runtime_error(*dir + "/summary.json: cannot open (not a run folder?)");
    if (!base_file) throw std::runtime_error(*baseline + ": cannot open the baseline");
    try {
      now_file >> now;
      base_file >> base;
    } catch (const std::exception& e) {
      throw std::runtime_error(*baseline + " or " + *dir + "/summary.json: not valid JSON: " + e.what());
    }
    const CheckResult r = CheckAgainstBaseline(now, base, *alpha);
    for (const auto& line : r.lines) std::cout << line << "\n";
    std::cout << (r.regressed ? "REGRESSION: success rate dropped significantly\n" : "no significant drop\n");
    if (r.regressed) ExitCode() = 1;
  });
}

}  // namespace nasgrasp::app
