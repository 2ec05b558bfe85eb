// End to end through the command line: `nasgrasp run` on a small antipodal experiment, `check`
// exiting 1 against a much better baseline, 0 against its own result and 2 against another
// experiment's, and a bad experiment file rejected with exit code 2 before any trial runs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::RunNasgrasp;
using nasgrasp::testing::RunNasgraspUnderMpirun;

// A fresh temporary folder holding exp.yaml: `count` random poses of `object` for the antipodal
// baseline.
fs::path ExperimentFolder(const std::string& folder, const std::string& name, int seed, int count,
                          const std::string& strips, const std::string& object = "box") {
  const fs::path dir = fs::temp_directory_path() / folder;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "exp.yaml") << "name: " << name << "\nseed: " << seed << "\ndetector: {baseline: antipodal}\n"
                                  << "objects:\n  - {name: " << object << ", poses: random, count: " << count << "}\n"
                                  << "outputs: {strips: " << strips << "}\n";
  return dir;
}

TEST(RunCommandTest, RunThenCheckAgainstBaselines) {
  const fs::path dir = ExperimentFolder("nasgrasp_cli_run", "cli", 3, 4, "all", "glass");
  const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  EXPECT_THAT(run.text, HasSubstr("cli: "));
  EXPECT_THAT(run.text, HasSubstr("report: "));
  EXPECT_TRUE(fs::exists(dir / "out" / "strips" / "trial_00000.png"));
  nlohmann::json summary;
  std::ifstream(dir / "out" / "summary.json") >> summary;
  EXPECT_EQ(summary["trials"], 4);
  for (const char* key : {"successes", "rate", "ci95", "per_object"}) EXPECT_TRUE(summary.contains(key)) << key;

  const auto same = RunNasgrasp("check " + (dir / "out").string() + " --baseline " + (dir / "out" / "summary.json").string());
  EXPECT_EQ(same.exit_code, 0) << same.text;
  // A baseline that succeeded 100 times out of 100.
  nlohmann::json better = summary;
  better["trials"] = 100;
  better["successes"] = 100;
  for (auto& [d, det] : better["per_detector"].items()) {
    det["trials"] = 100;
    det["successes"] = 100;
    for (auto& [o, c] : det["per_object"].items()) {
      c["trials"] = 100;
      c["successes"] = 100;
    }
  }
  std::ofstream(dir / "better.json") << better.dump();
  const auto worse = RunNasgrasp("check " + (dir / "out").string() + " --baseline " + (dir / "better.json").string());
  // 4 trials against 100/100 flag 3 or fewer successes: a true rate 33.1 points lower is flagged
  // 80 % of the time (exact, Python's math.comb).
  EXPECT_THAT(worse.text, HasSubstr("smallest drop detectable with power 0.8 (one-sided Fisher, alpha 0.05, 4 trials): "
                                    "33.1 points"));
  // The transparent glass leaves the detector holes only: 0 of 4, so the drop is certain.
  ASSERT_EQ(summary["successes"], 0) << "the glass is meant to defeat the antipodal detector";
  EXPECT_EQ(worse.exit_code, 1) << worse.text;
  EXPECT_THAT(worse.text, HasSubstr("REGRESSED"));
  EXPECT_THAT(worse.text, HasSubstr("all                            0/4   vs baseline 100/100"));
  // A second run into the same folder is refused without --resume.
  const auto again = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.text, HasSubstr("--resume"));
}

// `check` compares like with like: another experiment's baseline is refused with exit 2, naming
// the field, before any figure is printed; --allow-different compares anyway and says so.
TEST(RunCommandTest, CheckRefusesAnotherExperimentsBaseline) {
  const fs::path a = ExperimentFolder("nasgrasp_cli_like_a", "like", 3, 2, "none");
  const fs::path b = ExperimentFolder("nasgrasp_cli_like_b", "like", 4, 2, "none");
  for (const fs::path& dir : {a, b}) {
    const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string());
    ASSERT_EQ(run.exit_code, 0) << run.text;
  }
  const std::string check = "check " + (a / "out").string() + " --baseline " + (b / "out" / "summary.json").string();
  const auto refused = RunNasgrasp(check);
  EXPECT_EQ(refused.exit_code, 2) << refused.text;
  EXPECT_THAT(refused.text, HasSubstr("is not a baseline of the run"));
  EXPECT_THAT(refused.text, HasSubstr("seed: 4 -> 3"));
  EXPECT_THAT(refused.text, ::testing::Not(HasSubstr("vs baseline")));
  const auto allowed = RunNasgrasp(check + " --allow-different");
  EXPECT_NE(allowed.exit_code, 2) << allowed.text;
  EXPECT_THAT(allowed.text, HasSubstr("--allow-different"));
  EXPECT_THAT(allowed.text, HasSubstr("seed: 4 -> 3"));
  EXPECT_THAT(allowed.text, HasSubstr("vs baseline"));
}

TEST(RunCommandTest, MpiRanksGiveTheSameRowsAsOneProcess) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = ExperimentFolder("nasgrasp_cli_mpi", "mpi", 9, 3, "none");
  ASSERT_EQ(RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "one").string()).exit_code, 0);
  const auto mpi = RunNasgraspUnderMpirun(2, "run " + (dir / "exp.yaml").string() + " --out " + (dir / "two").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.text;
  auto rows = [](const fs::path& csv) {
    std::ifstream file(csv);
    std::vector<std::string> out;
    std::string line;
    while (std::getline(file, line)) {
      // Drop the two wall-time columns (22 and 23 of 24).
      std::vector<std::string> f;
      std::stringstream in(line);
      std::string x;
      while (std::getline(in, x, ',')) f.push_back(x);
      if (f.size() >= 24) f.erase(f.begin() + 21, f.begin() + 23);
      std::string joined;
      for (const auto& y : f) joined += y + ",";
      out.push_back(joined);
    }
    return out;
  };
  EXPECT_EQ(rows(dir / "one" / "trials.csv"), rows(dir / "two" / "trials.csv"));
}

// A file's rows with the columns that are wall times removed (named by the header).
std::vector<std::string> RowsWithoutTimes(const fs::path& csv) {
  std::ifstream file(csv);
  std::vector<std::string> out;
  std::string line;
  std::vector<bool> keep;
  while (std::getline(file, line)) {
    std::vector<std::string> f;
    std::stringstream in(line);
    std::string x;
    while (std::getline(in, x, ',')) f.push_back(x);
    if (keep.empty()) {
      for (const auto& name : f) keep.push_back(name != "detect_s" && name != "trial_s" && name != "round_s");
    }
    std::string joined;
    for (std::size_t i = 0; i < f.size(); ++i) joined += (i < keep.size() && !keep[i]) ? "," : f[i] + ",";
    out.push_back(joined);
  }
  return out;
}

TEST(RunCommandTest, ClutterRunsPrintGsrAndDrAndMpiRanksGiveTheSameRounds) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_cli_clutter";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "clutter.yaml") << "name: clutter_cli\nseed: 4\ndetector: {baseline: antipodal}\n"
                                         "clutter: {scenario: packed, objects: 3, set: [toy_block, can], rounds: 3}\n"
                                         "outputs: {strips: none}\n";
  const auto one = RunNasgrasp("run " + (dir / "clutter.yaml").string() + " --out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.text;
  EXPECT_THAT(one.text, HasSubstr("clutter_cli (clutter removal, packed):"));
  EXPECT_THAT(one.text, ::testing::ContainsRegex("antipodal +GSR [0-9]+/[0-9]+ .* DR [0-9]+/[0-9]+ .* 3 rounds"));
  const auto gate = RunNasgrasp("check " + (dir / "one").string() + " --baseline " + (dir / "one" / "summary.json").string());
  EXPECT_EQ(gate.exit_code, 0) << gate.text;
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const auto mpi = RunNasgraspUnderMpirun(2, "run " + (dir / "clutter.yaml").string() + " --out " + (dir / "two").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.text;
  EXPECT_EQ(RowsWithoutTimes(dir / "one" / "rounds.csv"), RowsWithoutTimes(dir / "two" / "rounds.csv"));
  EXPECT_EQ(RowsWithoutTimes(dir / "one" / "attempts.csv"), RowsWithoutTimes(dir / "two" / "attempts.csv"));
  EXPECT_EQ(RowsWithoutTimes(dir / "one" / "rounds.csv").size(), 4u);  // the header and 3 rounds
}

std::string ReadText(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// A sweep under mpirun: each rank a shard of every value, rank 0 merging them value by value, so
// the folder holds the trials, table and plot one process writes.
TEST(RunCommandTest, ASweepUnderMpirunGivesTheTrialsOfOneProcess) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_cli_mpi_sweep_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.yaml") << "name: mpi_sweep\nseed: 4\ndetectors:\n  - {baseline: hint}\n  - {baseline: antipodal}\n"
                                    << "objects:\n  - {name: box, poses: random, count: 3}\noutputs: {strips: none}\n"
                                    << "sweep: {field: trial.force_limit_n, values: [40, 2]}\n";
  const auto one = RunNasgrasp("--quiet run " + (dir / "sweep.yaml").string() + " --out " + (dir / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.text;
  const auto mpi = RunNasgraspUnderMpirun(2, "run " + (dir / "sweep.yaml").string() + " --out " + (dir / "two").string());
  ASSERT_EQ(mpi.exit_code, 0) << mpi.text;
  const auto rows = RowsWithoutTimes(dir / "one" / "trials.csv");
  EXPECT_EQ(rows.size(), 1u + 2 * 2 * 3);  // the header, 2 values x 2 detectors x 3 poses
  EXPECT_EQ(RowsWithoutTimes(dir / "two" / "trials.csv"), rows);
  EXPECT_EQ(ReadText(dir / "two" / "sweep.csv"), ReadText(dir / "one" / "sweep.csv"));
  EXPECT_TRUE(fs::exists(dir / "two" / "sweep.png"));
  fs::remove_all(dir);
}

TEST(RunCommandTest, BadExperimentIsRejectedBeforeAnyTrial) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_cli_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "name: bad\ndetector: {model: missing.pt}\nobjects:\n  - {name: teapot}\n";
  const auto run = RunNasgrasp("run " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.text;
  EXPECT_THAT(run.text, HasSubstr("bad.yaml"));
  EXPECT_THAT(run.text, HasSubstr("detectors[0].model"));
  EXPECT_THAT(run.text, HasSubstr("objects[0].name"));
  EXPECT_FALSE(fs::exists(dir / "out" / "trials.csv"));
}

}  // namespace
}  // namespace nasgrasp
