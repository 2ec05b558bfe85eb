// Labelling benchmark: the dataset labeller (floating gripper, sim/gripper_labeller.h) against the
// full UR5 trial (sim/single_trial.h, the experiments' settings) on the same candidates, drawn
// and planned as `nasgrasp dataset generate` draws them (single objects), in one run on one core.
// Usage: labeller_bench [--scenes N] [--candidates K]

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "runner/dataset_generator.h"
#include "sim/memory_tuning.h"
#include "sim/single_trial.h"

int main(int argc, char** argv) {
  using namespace nasgrasp;
  using Clock = std::chrono::steady_clock;
  KeepFreedMemory();
  int scenes = 6, candidates = 12;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--scenes") == 0) scenes = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--candidates") == 0) candidates = std::max(1, std::atoi(argv[i + 1]));
  }
  DatasetGeneratorConfig config;
  config.out_dir = (std::filesystem::temp_directory_path() / "nasgrasp-labeller-bench").string();
  config.candidates.planned = candidates;
  config.draw.pile_fraction = 0.0;
  const TrialConfig trial;
  RendererCache renderers;
  double labeller_s = 0.0, trial_s = 0.0;
  int attempts = 0, labeller_successes = 0, trial_successes = 0;
  for (int index = 0; index < scenes; ++index) {
    const PreparedScene scene = PrepareScene(config, index, &renderers);
    if (scene.problem) continue;
    const LabelledObject object = ResolveSceneObjects(scene.scene, config.out_dir).front();
    for (const Candidate& c : scene.candidates) {
      if (!c.plan.command) continue;
      auto t0 = Clock::now();
      labeller_successes += scene.labeller->Label(*c.plan.command, c.target).grasp.success;
      auto t1 = Clock::now();
      TrialScene full = SetUpTrialScene(trial, object.spec, object.placement);
      trial_successes += GraspInScene(trial, &full, *c.plan.command).grasp.success;
      auto t2 = Clock::now();
      labeller_s += std::chrono::duration<double>(t1 - t0).count();
      trial_s += std::chrono::duration<double>(t2 - t1).count();
      ++attempts;
    }
  }
  std::printf("%-40s %10s %12s %10s\n", "case (same candidates, one core)", "attempts", "attempts/s", "vs base");
  std::printf("%-40s %10d %12.1f %10.2f\n", "baseline: full UR5 trial", attempts, attempts / trial_s, 1.0);
  std::printf("%-40s %10d %12.1f %10.2f\n", "dataset labeller (floating gripper)", attempts, attempts / labeller_s,
              trial_s / labeller_s);
  std::printf("successes: trial %d, labeller %d of %d (targets: >= 10x the trial, >= 60 attempts/s)\n",
              trial_successes, labeller_successes, attempts);
}
