// Physics benchmark: simulation steps per second and scripted grasp trials per second, each
// against a baseline measured in the same run (a bare arm holding still beside a box).
// Usage: sim_bench [--repeats N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_median.h"
#include "common/memory_tuning.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;

// Runs `work` `repeats` times; returns the median of (units of work) / second.
double MedianRate(int repeats, const std::function<double()>& work) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    const double units = work();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    rates.push_back(units / seconds);
  }
  return bench::Median(rates);
}

double BareArmSteps() {
  TrialConfig config;
  World world(config.world);
  Robot robot(&world, config.robot, JointVector::Zero());
  const JointVector q = MoveToHome(&robot, config.sequence);
  SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  const int steps = 2400;
  for (int k = 0; k < steps; ++k) {
    robot.CommandArm(q, JointVector::Zero());
    world.Step();
  }
  return steps;
}

struct TrialCase {
  const char* name;
  const char* object;
  Eigen::Vector3d p_WT;
  int multipoint_iterations = WorldConfig{}.convex_multipoint_iterations;  ///< 0: Bullet's default
  bool separating_axis_test = WorldConfig{}.separating_axis_test;          ///< false: Bullet's default
  bool warm_starting = WorldConfig{}.articulated_warm_starting;            ///< false: Bullet's default
  bool robot_rolling = WorldConfig{}.robot_rolling_friction;               ///< true: before setting 11
  double sleep_below_mps = TrialConfig{}.sleep_below_mps;                   ///< 0: before setting 12
  int solver_iterations = WorldConfig{}.solver_iterations;                  ///< 150: before setting 13
};

}  // namespace
}  // namespace nasgrasp

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int repeats = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
  }
  LoadUr5WithGripper(RobotConfig{});  // parse the URDFs once, outside the timings

  const double baseline = MedianRate(repeats, BareArmSteps);
  std::printf("%-34s %12s %12s %10s\n", "case", "steps/s", "trials/s", "vs base");
  std::printf("%-34s %12.0f %12s %10.2f\n", "baseline: arm holding + box", baseline, "-", 1.0);

  const TrialCase cases[] = {
      {"grasp trial: box (success)", "box", {0.5, 0.0, 0.025}},
      {"grasp trial: cylinder (success)", "cylinder", {0.5, 0.0, 0.07}},
      {"grasp trial: box (missed)", "box", {0.5, 0.12, 0.025}},
      // The cost of the multipoint contacts (docs/physics.md): the same trials without them.
      {"box, no multipoint contacts", "box", {0.5, 0.0, 0.025}, 0},
      {"cylinder, no multipoint contacts", "cylinder", {0.5, 0.0, 0.07}, 0},
      {"box, no separating-axis test", "box", {0.5, 0.0, 0.025}, 3, false},
      {"box, no articulated warm starting", "box", {0.5, 0.0, 0.025}, 3, true, false},
      {"cylinder, no articulated warm start", "cylinder", {0.5, 0.0, 0.07}, 3, true, false},
      // The pads' rolling rows (docs/physics.md, setting 11): the same trials with them.
      {"box, pads with rolling friction", "box", {0.5, 0.0, 0.025}, 3, true, true, true},
      {"cylinder, pads with rolling friction", "cylinder", {0.5, 0.0, 0.07}, 3, true, true, true},
      // Objects asleep from the settle until the gripper comes near (setting 12): without it.
      {"box, never asleep", "box", {0.5, 0.0, 0.025}, 3, true, true, false, 0.0},
      {"cylinder, never asleep", "cylinder", {0.5, 0.0, 0.07}, 3, true, true, false, 0.0},
      // The solver's cap (setting 13): the cap before it.
      {"box, solver cap 150", "box", {0.5, 0.0, 0.025}, 3, true, true, false, TrialConfig{}.sleep_below_mps, 150},
      {"cylinder, solver cap 150", "cylinder", {0.5, 0.0, 0.07}, 3, true, true, false, TrialConfig{}.sleep_below_mps, 150},
  };
  for (const auto& c : cases) {
    int steps = 0;
    std::string reason;
    const double trials_per_s = MedianRate(repeats, [&] {
      GraspCommand command;
      command.p_WT = c.p_WT;
      TrialConfig config;
      config.world.convex_multipoint_iterations = c.multipoint_iterations;
      config.world.separating_axis_test = c.separating_axis_test;
      config.world.articulated_warm_starting = c.warm_starting;
      config.world.robot_rolling_friction = c.robot_rolling;
      config.sleep_below_mps = c.sleep_below_mps;
      config.world.solver_iterations = c.solver_iterations;
      const TrialResult r = RunPrimitiveTrial(config, DefaultPrimitive(c.object), ObjectPlacement{}, command);
      steps = r.grasp.steps + r.settle_steps;
      reason = ReasonName(r.grasp.reason);
      return 1.0;
    });
    std::printf("%-34s %12.0f %12.2f %10.2f   (%d steps, outcome reason: %s)\n", c.name,
                trials_per_s * steps, trials_per_s, trials_per_s * steps / baseline, steps,
                reason.c_str());
  }
  std::printf("target: >= 20 rigid-object trials/s per core (physics only)\n");
  return 0;
}
