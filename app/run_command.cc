// `nasgrasp run EXPERIMENT.yaml`, `nasgrasp merge DIR...`, `nasgrasp check DIR --baseline FILE|--compare A,B`:
// batch grasp experiments (runner/runs/experiment_run.h, runner/runs/report.h).

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "app/commands.h"
#include "app/mpi_ranks.h"
#include "runner/runs/experiment_run.h"
#include "runner/runs/json_file.h"
#include "runner/runs/report.h"
#include "runner/runs/run_identity.h"
#include "runner/runs/sweep_check.h"
#include "runner/runs/sweep_run.h"

namespace nasgrasp::app {
namespace {

struct RunFlags {
  std::string experiment, out, shard;
  int jobs = 1;
  bool resume = false;
};


// `check DIR --compare A,B`: exit 1 unless A is significantly above B.
void CompareInRun(const std::string& dir, const std::string& pair, double alpha) {
  const auto comma = pair.find(',');
  if (comma == std::string::npos || pair.find(',', comma + 1) != std::string::npos) {
    throw std::invalid_argument("--compare '" + pair + "': expected two detector names, A,B");
  }
  const std::string a = pair.substr(0, comma), b = pair.substr(comma + 1);
  const GapResult r = CompareDetectors(ReadJsonFile(dir + "/summary.json", "(not a run folder?)"), a, b, alpha);
  for (const auto& line : r.lines) std::cout << line << "\n";
  std::cout << a << (r.significant ? " is significantly above " : " is not significantly above ") << b
            << " (one-sided Fisher exact test, alpha " << alpha << ")\n";
  if (!r.significant) ExitCode() = 1;
}

// `check --baseline`: a baseline of another experiment or detector is refused (exit 2), naming
// each difference, unless `allow` says to compare anyway.
void RefuseUnlikeBaseline(const std::string& dir, const std::string& baseline_path, const nlohmann::json& baseline,
                          bool allow) {
  const auto differences = BaselineDifferences(baseline, ReadRunIdentity(dir));
  if (differences.empty()) return;
  std::string text;
  for (const auto& d : differences) text += "\n  " + d;
  if (!allow) {
    throw std::invalid_argument(baseline_path + " is not a baseline of the run in " + dir + " (baseline -> run):" + text +
                                "\ncompare with a baseline of the same experiment and detectors, or pass --allow-different");
  }
  std::cout << "comparing with a baseline of another experiment or detector (--allow-different):" << text << "\n";
}

void PrintSummary(const std::string& dir) {
  const nlohmann::json s = ReadJsonFile(dir + "/summary.json", "the run's summary");
  if (s.contains("clutter")) {  // GSR over attempts and DR over objects placed, per detector
    std::printf("%s (clutter removal, %s):\n", s["name"].get<std::string>().c_str(),
                s["clutter"]["scenario"].get<std::string>().c_str());
    for (const auto& [d, c] : s["clutter"]["per_detector"].items()) {
      const auto &g = c["gsr"], &r = c["dr"];
      std::printf("  %-14s GSR %d/%d (%.1f%%, 95%% CI %.1f-%.1f%%)  DR %d/%d (%.1f%%)  %d rounds\n", d.c_str(),
                  g["successes"].get<int>(), g["n"].get<int>(), 100 * g["rate"].get<double>(),
                  100 * g["ci95"][0].get<double>(), 100 * g["ci95"][1].get<double>(), r["successes"].get<int>(),
                  r["n"].get<int>(), 100 * r["rate"].get<double>(), c["rounds"].get<int>());
    }
    std::printf("report: %s/report.html\n", dir.c_str());
    return;
  }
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

// One line per value and detector, from sweep.csv.
void PrintSweep(const std::string& dir) {
  const Sweep sweep = ReadSweepJson(dir);
  std::printf("sweep of %s over %zu values:\n", sweep.field.c_str(), sweep.values.size());
  std::ifstream table(dir + "/sweep.csv");
  std::string line;
  std::getline(table, line);  // header
  while (std::getline(table, line)) std::printf("  %s\n", line.c_str());
  std::printf("table: %s/sweep.csv, plot: %s/sweep.png\n", dir.c_str(), dir.c_str());
}

// Under mpirun: each rank runs its share as a shard in TOP/ranks/rankN, then rank 0 merges them
// into TOP (the folder a single process would have written).
void RunOnRanks(const MpiRanks& mpi, RunOptions options, const std::function<void(const RunOptions&)>& run,
                const std::function<void(const std::vector<std::string>&, const std::string&)>& merge) {
  const std::string top = options.out_dir;
  auto rank_dir = [&](int r) { return top + "/ranks/rank" + std::to_string(r); };
  options.shard = mpi.rank;
  options.shards = mpi.size;
  options.out_dir = rank_dir(mpi.rank);
  options.progress = mpi.rank == 0;
  run(options);
  MpiBarrier();
  if (mpi.rank != 0) return;
  std::vector<std::string> dirs;
  for (int r = 0; r < mpi.size; ++r) dirs.push_back(rank_dir(r));
  merge(dirs, top);
}

void Run(const RunFlags& f) {
  const std::optional<Sweep> sweep = ReadSweep(f.experiment);
  const Experiment experiment = sweep ? SweptExperiment(f.experiment, *sweep, 0) : LoadExperiment(f.experiment);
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
    if (!f.shard.empty()) throw std::invalid_argument("--shard cannot be combined with mpirun");
    RunOnRanks(mpi, options, [&](const RunOptions& o) {
      if (sweep) {
        RunSweep(f.experiment, *sweep, o);
      } else {
        RunExperiment(experiment, o);
      }
    }, [&](const std::vector<std::string>& dirs, const std::string& top) {
      if (sweep) {
        MergeSweeps(dirs, top);
        PrintSweep(top);
      } else {
        MergeRuns(dirs, top);
        PrintSummary(top);
      }
    });
    return;
  }
  if (sweep) {
    RunSweep(f.experiment, *sweep, options);
    PrintSweep(options.out_dir);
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
    if (!dirs->empty() && std::filesystem::exists(std::filesystem::path(dirs->front()) / "sweep.json")) {
      MergeSweeps(*dirs, *merge_out);
      PrintSweep(*merge_out);
      return;
    }
    MergeRuns(*dirs, *merge_out);
    PrintSummary(*merge_out);
  });

  auto dir = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  auto alpha = std::make_shared<double>(0.05);
  auto gap = std::make_shared<std::string>();
  auto* check = app->add_subcommand(
      "check", "Exit 1 when success rates dropped significantly below a baseline, or (--compare A,B) when "
               "detector A is not significantly above B");
  check->add_option("dir", *dir, "Run folder")->required();
  auto* base_opt = check->add_option("--baseline", *baseline,
                                     "A summary.json to compare with (results/*.json); for a sweep, a baseline sweep folder");
  check->add_option("--compare", *gap, "A,B: is detector A significantly above B in this run (one-sided)")
      ->excludes(base_opt);
  check->add_option("--alpha", *alpha, "Significance level (per object: Bonferroni)")
      ->check(CLI::Range(1e-12, 0.5))
      ->capture_default_str();
  auto allow_different = std::make_shared<bool>(false);
  check->add_flag("--allow-different", *allow_different,
                  "Compare with a baseline of another experiment or detector (the differences are printed)")
      ->needs(base_opt);
  check->callback([dir, baseline, gap, alpha, allow_different] {
    if (!gap->empty()) {
      if (IsSweepFolder(*dir)) {
        throw std::invalid_argument("check --compare: " + *dir + " is a sweep; compare within one value's run, " +
                                    *dir + "/values/NN");
      }
      CompareInRun(*dir, *gap, *alpha);
      return;
    }
    if (baseline->empty()) throw std::invalid_argument("check: give --baseline FILE or --compare A,B");
    if (IsSweepFolder(*dir)) {
      const CheckResult r = CheckSweepAgainstBaseline(*dir, *baseline, *alpha, *allow_different);
      for (const auto& line : r.lines) std::cout << line << "\n";
      std::cout << (r.regressed ? "REGRESSION: success rate dropped significantly at a value\n"
                                : "no significant drop at any value\n");
      if (r.regressed) ExitCode() = 1;
      return;
    }
    const nlohmann::json base = ReadJsonFile(*baseline, "baseline");
    RefuseUnlikeBaseline(*dir, *baseline, base, *allow_different);
    const CheckResult r = CheckAgainstBaseline(ReadJsonFile(*dir + "/summary.json", "(not a run folder?)"), base, *alpha);
    for (const auto& line : r.lines) std::cout << line << "\n";
    std::cout << (r.regressed ? "REGRESSION: success rate dropped significantly\n" : "no significant drop\n");
    if (r.regressed) ExitCode() = 1;
  });
}

}  // namespace nasgrasp::app
