// Sweeps (experiments/experiment_sweep.h, runner/runs/sweep_run.h): each value runs the trials a
// file with that value set by hand runs; a list path sets every item; an unknown field and an
// out-of-range value get the field table's errors; shards of a sweep merge to the whole sweep.

#include "runner/runs/sweep_run.h"

#include "runner/runs/sweep_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_support.h"
#include "tests/support/trial_outcomes.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;
using nasgrasp::testing::Outcomes;

fs::path Folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_sweep_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Hand-picked grasps on two boxes; `extra` is appended (a sweep block, or a field set by hand).
std::string WriteExperiment(const fs::path& dir, const std::string& file, const std::string& extra) {
  std::ofstream(dir / file) << "name: sweep\nseed: 6\ndetector: {baseline: hint}\n"
                            << "objects:\n  - {name: box, poses: random, count: 2}\n  - {name: can, poses: random, count: 1}\n"
                            << "outputs: {strips: none}\n" << extra;
  return (dir / file).string();
}

RunOptions Options(const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  o.jobs = 2;
  o.progress = false;
  return o;
}

TEST(SweepTest, EachValueRunsTheTrialsOfAFileWithThatValueSetByHand) {
  const fs::path dir = Folder("by_hand");
  const std::string path = WriteExperiment(dir, "sweep.yaml", "sweep: {field: trial.force_limit_n, values: [2, 40]}\n");
  const auto sweep = ReadSweep(path);
  ASSERT_TRUE(sweep);
  RunSweep(path, *sweep, Options(dir / "out"));
  const auto folders = SweepValueFolders((dir / "out").string(), *sweep);
  ASSERT_EQ(folders.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string by_hand = WriteExperiment(dir, "hand" + std::to_string(k) + ".yaml",
                                                "trial: {force_limit_n: " + sweep->values[k] + "}\n");
    const auto alone = RunExperiment(LoadExperiment(by_hand), Options(dir / ("hand" + std::to_string(k))));
    EXPECT_EQ(Outcomes(ReadRunTrials(folders[k])), Outcomes(alone)) << "value " << sweep->values[k];
  }
  // 2 N per pad cannot lift a 0.1 kg box; 40 N can: the sweep sees the difference.
  std::ifstream table(dir / "out" / "sweep.csv");
  std::string header, low, high;
  std::getline(table, header);
  std::getline(table, low);
  std::getline(table, high);
  EXPECT_EQ(header, "value,detector,successes,trials,rate,ci_low,ci_high");
  EXPECT_THAT(low, HasSubstr("2,hint,"));
  EXPECT_THAT(high, HasSubstr("40,hint,3,3,"));
  EXPECT_TRUE(fs::exists(dir / "out" / "sweep.png"));
  // Nominal first (2 N here), so the tolerance table finds no fall below 90 % of it.
  std::ifstream tolerance(dir / "out" / "tolerance.csv");
  std::string tolerance_header, tolerance_row;
  std::getline(tolerance, tolerance_header);
  std::getline(tolerance, tolerance_row);
  EXPECT_EQ(tolerance_row.rfind("hint,2,", 0), 0u) << tolerance_row;
  EXPECT_THAT(tolerance_row, HasSubstr(",-,"));
  std::ifstream trials(dir / "out" / "trials.csv");
  std::string first;
  std::getline(trials, first);
  EXPECT_EQ(first.rfind("value,index,seed,", 0), 0u) << first;
}

TEST(SweepTest, AListPathSetsEveryItemAndARangeGivesItsValues) {
  const fs::path dir = Folder("list");
  const std::string path = WriteExperiment(dir, "s.yaml", "sweep: {field: 'objects[*].scale', range: [0.8, 1.2, 0.2]}\n");
  const auto sweep = ReadSweep(path);
  ASSERT_TRUE(sweep);
  EXPECT_EQ(sweep->values, (std::vector<std::string>{"0.8", "1", "1.2"}));
  const Experiment e = SweptExperiment(path, *sweep, 2);
  ASSERT_EQ(e.objects.size(), 2u);
  for (const auto& o : e.objects) EXPECT_DOUBLE_EQ(o.scale, 1.2);
  const std::string one = WriteExperiment(dir, "one.yaml", "sweep: {field: 'objects[1].mass_kg', values: [0.2]}\n");
  const Experiment f = SweptExperiment(one, *ReadSweep(one), 0);
  EXPECT_DOUBLE_EQ(f.objects[1].mass_kg, 0.2);
  EXPECT_NE(f.objects[0].mass_kg, 0.2);
}

TEST(SweepTest, AnUnknownFieldOrAValueOutOfRangeGetsTheFieldTablesError) {
  const fs::path dir = Folder("bad");
  const std::string typo = WriteExperiment(dir, "typo.yaml", "sweep: {field: trial.force_limt_n, values: [10]}\n");
  EXPECT_THAT(ErrorOf([&] { SweptExperiment(typo, *ReadSweep(typo), 0); }), HasSubstr("trial.force_limt_n: unknown field"));
  const std::string range = WriteExperiment(dir, "range.yaml", "sweep: {field: trial.force_limit_n, values: [40, 300]}\n");
  const std::string message = ErrorOf([&] { RunSweep(range, *ReadSweep(range), Options(dir / "out")); });
  EXPECT_THAT(message, HasSubstr("trial.force_limit_n"));
  EXPECT_THAT(message, HasSubstr("300"));
  EXPECT_FALSE(fs::exists(dir / "out" / "values")) << "a bad value must stop the sweep before any trial";
  const std::string no_values = WriteExperiment(dir, "none.yaml", "sweep: {field: trial.force_limit_n}\n");
  EXPECT_THAT(ErrorOf([&] { ReadSweep(no_values); }), HasSubstr("sweep: give values"));
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(no_values); }), HasSubstr("this experiment is a sweep"));
}

TEST(SweepTest, ShardsMergeToTheWholeSweepAndAResumeKeepsIt) {
  const fs::path dir = Folder("shards");
  const std::string path = WriteExperiment(dir, "s.yaml", "sweep: {field: trial.force_limit_n, values: [5, 40]}\n");
  const Sweep sweep = *ReadSweep(path);
  RunSweep(path, sweep, Options(dir / "whole"));
  for (int shard = 0; shard < 2; ++shard) {
    RunOptions o = Options(dir / ("s" + std::to_string(shard)));
    o.shard = shard;
    o.shards = 2;
    RunSweep(path, sweep, o);
  }
  MergeSweeps({(dir / "s0").string(), (dir / "s1").string()}, (dir / "merged").string());
  const auto whole = SweepValueFolders((dir / "whole").string(), sweep);
  const auto merged = SweepValueFolders((dir / "merged").string(), sweep);
  for (std::size_t k = 0; k < whole.size(); ++k) {
    EXPECT_EQ(Outcomes(ReadRunTrials(merged[k])), Outcomes(ReadRunTrials(whole[k])));
  }
  RunOptions again = Options(dir / "whole");
  again.resume = true;
  RunSweep(path, sweep, again);  // nothing left to run
  EXPECT_EQ(Outcomes(ReadRunTrials(whole[0])), Outcomes(ReadRunTrials(merged[0])));
  const std::string other = WriteExperiment(dir, "o.yaml", "sweep: {field: trial.force_limit_n, values: [5, 20]}\n");
  EXPECT_THAT(ErrorOf([&] { RunSweep(other, *ReadSweep(other), again); }), HasSubstr("holds another sweep"));
}

// check compares a sweep with a baseline sweep value by value: itself passes, a baseline with
// more successes at one value is a drop at that value, another sweep is refused naming both.
TEST(SweepTest, CheckComparesEachValueWithTheBaselineSweepsValue) {
  const fs::path dir = Folder("check");
  const std::string path = WriteExperiment(dir, "s.yaml", "sweep: {field: trial.force_limit_n, values: [5, 40]}\n");
  const Sweep sweep = *ReadSweep(path);
  RunSweep(path, sweep, Options(dir / "run"));
  const std::string run = (dir / "run").string();
  ASSERT_TRUE(IsSweepFolder(run));
  EXPECT_FALSE(IsSweepFolder(SweepValueFolders(run, sweep)[0]));
  const CheckResult same = CheckSweepAgainstBaseline(run, run, 0.05, false);
  EXPECT_FALSE(same.regressed);
  EXPECT_THAT(same.lines.front(), HasSubstr("over 2 values, each at alpha 0.0250"));
  EXPECT_THAT(same.lines[1], HasSubstr("trial.force_limit_n = 5:"));

  // A baseline that held 30 of 30 at 40 N: the run's 3 of 3 is no significant drop, 0 of 3 is.
  fs::copy(run, dir / "better", fs::copy_options::recursive);
  const std::string better = (dir / "better").string();
  const std::string value1 = SweepValueFolders(better, sweep)[1] + "/summary.json";
  nlohmann::json s;
  std::ifstream(value1) >> s;
  ASSERT_EQ(s["successes"].get<int>(), 3);  // hand-picked grasps on the boxes and the can hold
  s["trials"] = 30;
  s["successes"] = 30;
  s["rate"] = 1.0;
  for (auto& [name, o] : s["per_object"].items()) {
    o["trials"] = 10 * o["trials"].get<int>();
    o["successes"] = 10 * o["successes"].get<int>();
  }
  for (auto& [name, d] : s["per_detector"].items()) {
    d["trials"] = 30;
    d["successes"] = 30;
  }
  std::ofstream(value1) << s.dump();
  EXPECT_FALSE(CheckSweepAgainstBaseline(run, better, 0.05, false).regressed);
  const std::string run_value1 = SweepValueFolders(run, sweep)[1] + "/summary.json";
  nlohmann::json r;
  std::ifstream(run_value1) >> r;
  r["successes"] = 0;
  r["rate"] = 0.0;
  for (auto& [name, o] : r["per_object"].items()) o["successes"] = 0;
  for (auto& [name, d] : r["per_detector"].items()) d["successes"] = 0;
  std::ofstream(run_value1) << r.dump();
  EXPECT_TRUE(CheckSweepAgainstBaseline(run, better, 0.05, false).regressed);

  const std::string other = WriteExperiment(dir, "o.yaml", "sweep: {field: trial.force_limit_n, values: [5, 20]}\n");
  RunSweep(other, *ReadSweep(other), Options(dir / "other"));
  EXPECT_THAT(ErrorOf([&] { CheckSweepAgainstBaseline(run, (dir / "other").string(), 0.05, false); }),
              HasSubstr("a sweep of trial.force_limit_n over [5, 20], the run in"));
}

// The shipped drift sweeps load at every value (a typo in one would surface only mid-run).
TEST(SweepTest, TheShippedDriftSweepsLoadAtEveryValue) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(NASGRASP_SOURCE_ROOT) / "experiments" / "drift")) {
    const auto sweep = ReadSweep(e.path().string());
    ASSERT_TRUE(sweep) << e.path();
    EXPECT_GE(sweep->values.size(), 4u) << e.path();
    for (std::size_t k = 0; k < sweep->values.size(); ++k) {
      EXPECT_EQ(ErrorOf([&] { SweptExperiment(e.path().string(), *sweep, k); }), "") << e.path() << " value " << k;
    }
    ++files;
  }
  // grip force, pad friction, depth noise, camera range and pose x 2, object scale, mass, colour,
  // print and gloss, light x 3
  EXPECT_EQ(files, 14);
}

}  // namespace
}  // namespace nasgrasp
