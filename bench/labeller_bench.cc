// Labelling benchmark: the dataset labeller (floating gripper, sim/trial/gripper_labeller.h) against the
// full UR5 trial (sim/trial/single_trial.h, the experiments' settings) on the same candidates, drawn
// and planned as `nasgrasp dataset generate` draws them (single objects), in one run on one core.
// The timing loop is the agreement check's (runner/dataset/label_agreement.h).
// Usage: labeller_bench [--scenes N] [--candidates K]

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "runner/dataset/label_agreement.h"
#include "common/memory_tuning.h"

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int scenes = 6, candidates = 12;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--scenes") == 0) scenes = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--candidates") == 0) candidates = std::max(1, std::atoi(argv[i + 1]));
  }
  DatasetGeneratorConfig config;
  config.out_dir = (std::filesystem::temp_directory_path() / "nasgrasp-labeller-bench").string();
  const AgreementTable t = MeasureAgreement(config, TrialConfig{}, scenes, candidates);
  std::printf("%-40s %10s %12s %10s\n", "case (same candidates, one core)", "attempts", "attempts/s", "vs base");
  std::printf("%-40s %10d %12.1f %10.2f\n", "baseline: full UR5 trial", t.size(), t.size() / t.trial_s, 1.0);
  std::printf("%-40s %10d %12.1f %10.2f\n", "dataset labeller (floating gripper)", t.size(), t.size() / t.labeller_s,
              t.trial_s / t.labeller_s);
  std::printf("agreement %.3f (targets: >= 10x the trial, >= 60 attempts/s)\n", t.agreement());
}
