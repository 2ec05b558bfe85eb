// Sweep benchmark: the wall seconds of one sweep (an experiment at several values of one field)
// against the same trials run as separate experiments, one per value, with the field set as a
// file that set it by hand would, in the same run and on one core. The sweep should cost what
// the separate runs cost, or less. It also checks that both give the same outcomes.
// Usage: sweep_bench [--repeats N] [--poses M]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench/bench_median.h"
#include "common/memory_tuning.h"
#include "runner/runs/sweep_run.h"
#include "sim/robot/grasp_outcome.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Three rigid targets at `poses` random poses each, the heuristic and the hand-picked grasps, the
// grip force swept over three values.
std::string WriteExperiment(const fs::path& dir, int poses) {
  const std::string source = NASGRASP_SOURCE_DIR;
  std::ofstream f(dir / "sweep.yaml");
  f << "name: sweep_bench\nseed: 7\n"
    << "detectors:\n  - {name: antipodal, baseline: antipodal}\n  - {name: hint, baseline: hint}\n"
    << "camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}\n"
    << "objects:\n";
  for (const char* name : {"can", "toy_block", "mug"}) {
    f << "  - {name: " << name << ", poses: random, count: " << poses << "}\n";
  }
  f << "outputs: {strips: none}\n"
    << "sweep: {field: trial.force_limit_n, values: [40, 10, 2.5]}\n";
  return (dir / "sweep.yaml").string();
}

std::vector<std::string> Outcomes(const std::vector<nasgrasp::TrialRecord>& trials) {
  std::vector<std::string> out;
  for (const auto& t : trials) out.push_back(t.detector + " " + std::to_string(t.index) + " " + nasgrasp::ReasonName(t.reason));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int repeats = 3, poses = 4;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--poses") == 0) poses = std::max(1, std::atoi(argv[i + 1]));
  }
  const fs::path root = fs::temp_directory_path() / ("nasgrasp_sweep_bench_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string path = WriteExperiment(root, poses);
  const Sweep sweep = *ReadSweep(path);
  std::vector<double> swept, separate;
  bool same = true;
  for (int r = 0; r < repeats; ++r) {
    RunOptions options;
    options.progress = false;
    options.out_dir = (root / ("sweep_" + std::to_string(r))).string();
    auto t0 = Clock::now();
    RunSweep(path, sweep, options);
    swept.push_back(Seconds(t0));
    const std::vector<std::string> folders = SweepValueFolders(options.out_dir, sweep);
    t0 = Clock::now();
    for (std::size_t k = 0; k < sweep.values.size(); ++k) {
      options.out_dir = (root / ("separate_" + std::to_string(r) + "_" + std::to_string(k))).string();
      const auto trials = RunExperiment(SweptExperiment(path, sweep, k), options);
      same = same && Outcomes(trials) == Outcomes(ReadRunTrials(folders[k]));
    }
    separate.push_back(Seconds(t0));
  }
  fs::remove_all(root);
  const double base = nasgrasp::bench::Median(separate), cost = nasgrasp::bench::Median(swept);
  const int trials = static_cast<int>(sweep.values.size()) * 3 * poses * 2;
  std::printf("%-52s %8s %10s %10s\n", "case (one core, median of repeats)", "trials", "s", "vs base");
  std::printf("%-52s %8d %10.2f %10.2f\n", "baseline: one experiment per value, run one by one", trials, base, 1.0);
  std::printf("%-52s %8d %10.2f %10.2f\n", "the sweep (sweep: block, one run folder)", trials, cost, cost / base);
  std::printf("same outcome and reason for every trial: %s\n", same ? "yes" : "NO");
  return same ? 0 : 1;
}
