// Batch runs with the antipodal baseline on a small experiment: the same outcomes whatever the
// number of workers or shards, a killed run resumed ends with every trial exactly once, and the
// regression check flags a much better baseline but not the run itself.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "common/file_lock.h"
#include "runner/runs/experiment_run.h"
#include "runner/runs/report.h"
#include "tests/support/test_support.h"
#include "tests/support/trial_outcomes.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;
using nasgrasp::testing::Outcomes;

Experiment Small() {
  // One file per test process: ctest runs this file's tests in parallel.
  const fs::path path = fs::temp_directory_path() / ("nasgrasp_small_experiment_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << R"(name: small
seed: 5
detectors:
  - {baseline: antipodal}
  - {baseline: hint}
camera: {noise: {enabled: true}}
objects:
  - {name: box, poses: random, count: 3}
  - {name: can, poses: random, count: 2}
outputs: {strips: failures}
)";
  return LoadExperiment(path.string());
}

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

TEST(ExperimentRunTest, SameOutcomesWhateverTheWorkersAndShards) {
  const Experiment ex = Small();
  RunOptions one{Fresh("nasgrasp_run_one").string(), 1, false, 0, 1, false};
  RunOptions two{Fresh("nasgrasp_run_two").string(), 2, false, 0, 1, false};
  const auto a = RunExperiment(ex, one), b = RunExperiment(ex, two);
  ASSERT_EQ(a.size(), 10u);
  EXPECT_EQ(Outcomes(a), Outcomes(b));
  for (const char* file : {"trials.csv", "summary.json", "confusion_antipodal.csv", "confusion_hint.png",
                           "comparison.md", "report.html", "experiment.yaml", "log.txt"}) {
    EXPECT_TRUE(fs::exists(fs::path(one.out_dir) / file)) << file;
  }
  // Two shards, merged.
  RunOptions s0{Fresh("nasgrasp_run_s0").string(), 1, false, 0, 2, false};
  RunOptions s1{Fresh("nasgrasp_run_s1").string(), 1, false, 1, 2, false};
  EXPECT_EQ(RunExperiment(ex, s0).size(), 5u);
  EXPECT_EQ(RunExperiment(ex, s1).size(), 5u);
  const auto merged = MergeRuns({s0.out_dir, s1.out_dir}, Fresh("nasgrasp_run_merged").string());
  EXPECT_EQ(Outcomes(merged), Outcomes(a));
  // Each detector faced the same scene: same object pose, same seed.
  EXPECT_EQ(a[0].seed, a[1].seed);
  EXPECT_EQ(a[0].x, a[1].x);
}

// `planner: off` on a detector runs exactly the trials of the trial block set to execute as
// predicted, and `planner: on` moves the TCP off the predicted pixel on the same trials.
TEST(ExperimentRunTest, APlannerOverrideRunsTheTrialsOfTheTrialBlockSetByHand) {
  const fs::path dir = Fresh("nasgrasp_run_planner_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string objects = "objects:\n  - {name: mug, poses: random, count: 3}\n  - {name: banana, poses: random, count: 3}\n"
                              "outputs: {strips: none}\n";
  std::ofstream(dir / "by_detector.yaml") << "name: p\nseed: 2\ndetectors:\n"
                                          << "  - {name: antipodal, baseline: antipodal, planner: off}\n"
                                          << "  - {name: planned, baseline: antipodal, planner: on}\n" << objects;
  std::ofstream(dir / "by_block.yaml") << "name: p\nseed: 2\ndetector: {name: antipodal, baseline: antipodal}\n"
                                       << "trial: {finger_check: false, grasp_centre: pixel}\n" << objects;
  RunOptions a{(dir / "a").string(), 2, false, 0, 1, false};
  RunOptions b{(dir / "b").string(), 2, false, 0, 1, false};
  const auto by_detector = RunExperiment(LoadExperiment((dir / "by_detector.yaml").string()), a);
  const auto by_block = RunExperiment(LoadExperiment((dir / "by_block.yaml").string()), b);
  ASSERT_EQ(by_detector.size(), 12u);
  ASSERT_EQ(by_block.size(), 6u);
  int moved = 0;
  for (std::size_t k = 0; k < by_block.size(); ++k) {
    const TrialRecord& off = by_detector[2 * k];
    const TrialRecord& on = by_detector[2 * k + 1];
    EXPECT_EQ(off.success, by_block[k].success) << k;
    EXPECT_EQ(off.reason, by_block[k].reason) << k;
    EXPECT_EQ(off.command.p_WT, by_block[k].command.p_WT) << k;
    if (off.detected && on.detected && (on.command.p_WT - off.command.p_WT).norm() > 1e-4) ++moved;
  }
  EXPECT_GT(moved, 0);  // the planner's centring moved at least one grasp
}

TEST(ExperimentRunTest, KilledRunResumesWithEveryTrialOnce) {
  const Experiment ex = Small();
  const fs::path dir = Fresh("nasgrasp_run_killed");
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // the run and its workers form one group, killed together as by Ctrl-C
    RunExperiment(ex, RunOptions{dir.string(), 2, false, 0, 1, false});
    _exit(0);
  }
  // Kill the whole run (parent and workers) once a few trials are on disk.
  for (int k = 0; k < 600 && ReadRunTrials(dir.string()).size() < 3; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  // The workers are gone too once the folder's lock is free (a worker inside fsync dies late).
  for (int k = 0; k < 200; ++k) {
    try {
      const FolderLock probe(dir.string());
      break;
    } catch (const std::runtime_error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  const std::size_t partial = ReadRunTrials(dir.string()).size();
  EXPECT_GE(partial, 3u);
  ASSERT_LT(partial, 10u) << "the kill came after the run had finished: nothing was left to resume";
  // Without --resume the folder is refused; with it the run completes.
  EXPECT_THROW(RunExperiment(ex, RunOptions{dir.string(), 2, false, 0, 1, false}), std::runtime_error);
  const auto resumed = RunExperiment(ex, RunOptions{dir.string(), 2, true, 0, 1, false});
  ASSERT_EQ(resumed.size(), 10u);
  std::set<int> indices;
  for (const auto& r : resumed) EXPECT_TRUE(indices.insert(r.index).second);
  const auto whole = RunExperiment(ex, RunOptions{Fresh("nasgrasp_run_whole").string(), 1, false, 0, 1, false});
  EXPECT_EQ(Outcomes(resumed), Outcomes(whole));
}

TEST(ReportTest, CheckFlagsAMuchBetterBaselineOnly) {
  std::vector<TrialRecord> records;
  for (int i = 0; i < 40; ++i) {
    TrialRecord r;
    r.index = i;
    r.detector = "d";
    r.object = i < 20 ? "a" : "b";
    r.success = i % 2 == 0;  // 50 %
    r.reason = r.success ? FailureReason::kNone : FailureReason::kMissed;
    records.push_back(r);
  }
  const nlohmann::json now = Summarize(records, "now");
  EXPECT_FALSE(CheckAgainstBaseline(now, now).regressed);
  std::vector<TrialRecord> better = records;
  for (auto& r : better) {
    r.success = true;
    r.reason = FailureReason::kNone;
  }
  const CheckResult check = CheckAgainstBaseline(now, Summarize(better, "baseline"));
  EXPECT_TRUE(check.regressed);
  const Wilson w = WilsonInterval(20, 40);
  EXPECT_NEAR(w.low, 0.352, 2e-3);  // Wilson interval of 20/40 at 95 %
  EXPECT_NEAR(w.high, 0.648, 2e-3);
  EXPECT_NEAR(FisherLowerTail(0, 5, 5, 5), 1.0 / 252.0, 1e-9);  // C(10,5) = 252
}

// A summary of one detector with these objects' successes out of 10 each.
nlohmann::json TenEach(const std::map<std::string, int>& successes) {
  std::vector<TrialRecord> records;
  for (const auto& [object, k] : successes) {
    for (int i = 0; i < 10; ++i) {
      TrialRecord r;
      r.index = static_cast<int>(records.size());
      r.detector = "d";
      r.object = object;
      r.success = i < k;
      r.reason = r.success ? FailureReason::kNone : FailureReason::kMissed;
      records.push_back(r);
    }
  }
  return Summarize(records, "ten");
}

// Per object, the level is alpha / the number of objects: a drop of 10/10 -> 6/10 has one-sided
// p = C(10,6) / C(20,16) = 210 / 4845 = 0.043, under 0.05 but over 0.025, and overall 16/20 against
// 20/20 has p = 4845 / 91390 = 0.053: not flagged. Without the correction it would be.
TEST(ReportTest, ThePerObjectLevelIsCorrectedForTheNumberOfObjects) {
  EXPECT_NEAR(FisherLowerTail(6, 10, 10, 10), 210.0 / 4845.0, 1e-12);
  EXPECT_NEAR(FisherLowerTail(16, 20, 20, 20), 4845.0 / 91390.0, 1e-12);
  const CheckResult check = CheckAgainstBaseline(TenEach({{"a", 6}, {"b", 10}}), TenEach({{"a", 10}, {"b", 10}}));
  EXPECT_FALSE(check.regressed);
}

// A drop on one object stays a regression whatever the objects after it show.
TEST(ReportTest, ADropIsNotMaskedByTheObjectsAfterIt) {
  const CheckResult check = CheckAgainstBaseline(TenEach({{"a", 0}, {"b", 10}, {"c", 10}}),
                                                 TenEach({{"a", 10}, {"b", 10}, {"c", 10}}));
  EXPECT_TRUE(check.regressed);
  int flagged = 0;
  for (const auto& line : check.lines) flagged += line.find("REGRESSED") != std::string::npos;
  EXPECT_EQ(flagged, 2);  // overall and d/a
}

TEST(ReportTest, CompareDetectorsTellsASignificantGapFromANoisyOne) {
  // The same 40 trials for three detectors: 38, 30 and 20 successes.
  std::vector<TrialRecord> records;
  const std::map<std::string, int> successes{{"strong", 38}, {"middling", 30}, {"weak", 20}};
  for (const auto& [name, k] : successes) {
    for (int i = 0; i < 40; ++i) {
      TrialRecord r;
      r.index = static_cast<int>(records.size());
      r.detector = name;
      r.object = i < 20 ? "a" : "b";
      r.success = i < k;
      r.reason = r.success ? FailureReason::kNone : FailureReason::kMissed;
      records.push_back(r);
    }
  }
  const nlohmann::json summary = Summarize(records, "compare");
  const GapResult big = CompareDetectors(summary, "strong", "weak");
  EXPECT_TRUE(big.significant);
  EXPECT_THAT(big.lines[0], HasSubstr("38/40  vs  20/40"));
  ASSERT_EQ(big.lines.size(), 3u);  // overall, then objects a and b
  EXPECT_FALSE(CompareDetectors(summary, "weak", "strong").significant);  // one-sided
  EXPECT_FALSE(CompareDetectors(summary, "middling", "middling").significant);
  EXPECT_THAT(ErrorOf([&] { CompareDetectors(summary, "strong", "absent"); }),
              HasSubstr("'absent' is not in this run (it has: middling, strong, weak)"));
}

}  // namespace
}  // namespace nasgrasp
