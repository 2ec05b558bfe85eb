// Soft-body benchmark: steps per second of a sponge squeeze and of a tissue grasp, against the
// same arm holding still beside a rigid box at the same number of internal sub-steps, measured
// in the same run; then the seconds of a hand-picked grasp on each deformable at poses no
// experiment uses, with the body simulated throughout (the baseline) and parked while the
// gripper is far (the default), on the same poses. Usage: soft_bench [--repeats N] [--poses N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "bench/bench_median.h"
#include "objects/catalogue.h"
#include "common/memory_tuning.h"
#include "common/seeding.h"
#include "sim/trial/single_trial.h"
#include "sim/trial/squeeze_check.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

// Median over `repeats` of (steps returned by `work`) / wall second.
double MedianStepRate(int repeats, const std::function<int()>& work) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    const int steps = work();
    rates.push_back(steps / std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return bench::Median(rates);
}

int ArmBesideBox(int substeps) {
  TrialConfig config;
  config.world.substeps = substeps;
  World world(config.world);
  Robot robot(&world, config.robot, JointVector::Zero());
  const JointVector q = MoveToHome(&robot, config.sequence);
  SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  const int steps = 480;
  for (int k = 0; k < steps; ++k) {
    robot.CommandArm(q, JointVector::Zero());
    world.Step();
  }
  return steps;
}

double Uniform01(std::uint64_t* state) {
  return static_cast<double>(SplitMix64Next(state) >> 11) * 0x1.0p-53;
}

// Hand-picked grasps on the experiments' five deformables at `poses` poses each, drawn from a
// seed no experiment uses, with the soft body parked until the TCP is `wake_distance_m` away
// (0: simulated throughout). Prints one row and returns the median seconds per trial.
double DeformableTrials(int poses, double wake_distance_m, const char* label,
                        std::vector<std::string>* outcomes) {
  std::vector<double> seconds;
  int successes = 0;
  std::uint64_t state = 0x5eed50f7ULL;
  for (const char* name : {"sponge", "bubble_wrap", "tissue", "plastic_box", "paper_core"}) {
    const ObjectSpec spec = ResolveObject(name, 0.0, 0.0);
    for (int k = 0; k < poses; ++k) {
      ObjectPlacement placement;
      placement.x = 0.45 + 0.1 * Uniform01(&state);
      placement.y = -0.05 + 0.1 * Uniform01(&state);
      placement.yaw = -M_PI + 2 * M_PI * Uniform01(&state);
      TrialConfig config;
      config.robot.gripper.force_limit_n = 5.0;
      config.sequence.soft_wake_distance_m = wake_distance_m;
      const auto t0 = Clock::now();
      const TrialResult trial = RunTrial(config, spec, placement, std::nullopt);
      seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      successes += trial.grasp.success ? 1 : 0;
      outcomes->push_back(std::string(name) + " " + ReasonName(trial.grasp.reason));
    }
  }
  const double median = bench::Median(seconds);
  std::printf("%-44s %10.2f %10s   (%d/%zu held)\n", label, median, "", successes, seconds.size());
  return median;
}

}  // namespace
}  // namespace nasgrasp

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int repeats = 3, poses = 4;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--poses") == 0) poses = std::max(1, std::atoi(argv[i + 1]));
  }
  LoadUr5WithGripper(RobotConfig{});
  const ObjectSpec sponge = ResolveObject("sponge", 0.0, 0.0);
  const ObjectSpec tissue = ResolveObject("tissue", 0.0, 0.0);
  const int substeps = sponge.soft->substeps;

  const double baseline = MedianStepRate(repeats, [&] { return ArmBesideBox(substeps); });
  std::printf("%-44s %10s %10s\n", "case (all at " "the soft bodies' sub-steps)", "steps/s", "vs base");
  std::printf("%-44s %10.0f %10.2f\n", "baseline: arm holding + rigid box", baseline, 1.0);

  SqueezeReport squeeze;
  const double squeeze_rate = MedianStepRate(repeats, [&] {
    squeeze = SqueezeSoftObject(sponge, 10.0);
    return squeeze.steps;
  });
  std::printf("%-44s %10.0f %10.2f   (%d steps, %.0f%% compressed, %s)\n",
              "sponge squeeze at 10 N", squeeze_rate, squeeze_rate / baseline, squeeze.steps,
              100 * squeeze.compression, squeeze.outcome.c_str());

  TrialResult trial;
  const double tissue_rate = MedianStepRate(repeats, [&] {
    TrialConfig config;
    config.robot.gripper.force_limit_n = 5.0;
    trial = RunTrial(config, tissue, ObjectPlacement{}, std::nullopt);
    return trial.grasp.steps + static_cast<int>(config.settle_time_s * 240);
  });
  std::printf("%-44s %10.0f %10.2f   (%d steps, outcome reason: %s)\n", "tissue grasp at 5 N",
              tissue_rate, tissue_rate / baseline, trial.grasp.steps,
              ReasonName(trial.grasp.reason).c_str());

  std::printf("\n%-44s %10s %10s\n", "hand-picked grasps, 5 deformables at 5 N", "s/trial", "");
  std::vector<std::string> before, after;
  const double simulated = DeformableTrials(poses, 0.0, "baseline: simulated throughout", &before);
  const double parked = DeformableTrials(poses, TrialConfig{}.sequence.soft_wake_distance_m,
                                         "parked until the TCP is near (default)", &after);
  int same = 0;
  for (std::size_t i = 0; i < before.size(); ++i) same += before[i] == after[i] ? 1 : 0;
  std::printf("%-44s %10.2f   (same outcome and reason on %d of %zu poses)\n",
              "speed-up of the parked trial", simulated / parked, same, before.size());
  return 0;
}
