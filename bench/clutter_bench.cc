// Clutter-removal benchmark: seconds per 5-object pile round of experiments/clutter_pile.yaml
// (scene set-up, every attempt's rendering, detection and grasp), against the single-object trial
// of experiments/targets.yaml (the same detector, model II) in the same run, on one core.
// Target: a round in at most 3 s, detection included.
// Usage: clutter_bench [--rounds N] [--trials M] [--scenario pile|packed]

#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/memory_tuning.h"
#include "runner/clutter/clutter_round.h"
#include "runner/trials/trial_runner.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  torch::set_num_threads(1);
  int rounds = 10, trials = 20;
  std::string scenario = "pile";
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--rounds") == 0) rounds = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--trials") == 0) trials = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--scenario") == 0) scenario = argv[i + 1];
  }
  const std::string source = NASGRASP_SOURCE_DIR;
  Experiment single = LoadExperiment(source + "/experiments/targets.yaml");
  single.detectors.resize(1);  // model_ii
  Experiment clutter = LoadExperiment(source + "/experiments/clutter_" + scenario + ".yaml");
  clutter.detectors.resize(1);  // model_ii
  clutter.outputs.strips = "none";

  TrialWorker trial_worker(single);
  const auto plan = PlanTrials(single);
  const auto t_trials = Clock::now();
  for (int k = 0; k < trials; ++k) trial_worker.Run(plan[k % plan.size()], "");
  const double per_trial = Seconds(t_trials) / trials;

  ClutterWorker clutter_worker(clutter);
  const auto round_plan = PlanClutterRounds(clutter);
  int attempts = 0, objects = 0;
  const auto t_rounds = Clock::now();
  for (int k = 0; k < rounds; ++k) {
    const ClutterRoundResult r = clutter_worker.Run(round_plan[k % round_plan.size()], "");
    attempts += static_cast<int>(r.attempts.size());
    objects += r.round.placed;
  }
  const double per_round = Seconds(t_rounds) / rounds;

  std::printf("%-44s %8s %10s %10s\n", "case (model II, one core)", "items", "s/item", "vs base");
  std::printf("%-44s %8d %10.3f %10.2f\n", "baseline: single-object trial (targets)", trials, per_trial, 1.0);
  std::printf("%-44s %8d %10.3f %10.2f\n", ("clutter round (" + scenario + ", 5 objects drawn)").c_str(), rounds,
              per_round, per_round / per_trial);
  std::printf("%-44s %8d %10.3f %10.2f\n", "  per attempt (see, detect, grasp)", attempts,
              per_round * rounds / std::max(1, attempts), per_round * rounds / std::max(1, attempts) / per_trial);
  std::printf("%.1f objects placed and %.1f steps a round (target: a round in <= 3 s)\n",
              static_cast<double>(objects) / rounds, static_cast<double>(attempts) / rounds);
}
