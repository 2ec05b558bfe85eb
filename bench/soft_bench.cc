// Soft-body benchmark: steps per second of a sponge squeeze and of a tissue grasp, against the
// same arm holding still beside a rigid box at the same number of internal sub-steps, measured
// in the same run. Usage: soft_bench [--repeats N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "objects/catalogue.h"
#include "common/memory_tuning.h"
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
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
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

}  // namespace
}  // namespace nasgrasp

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int repeats = 3;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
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
  return 0;
}
