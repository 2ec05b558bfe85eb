// Clutter run folders (runner/runs/clutter_run.h): the same rounds whatever the workers or shards
// (merged), a run killed mid-round and resumed ends with every round once and the same rows as a
// whole run, and the summary's GSR and DR agree with the rounds and serve `check`.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "common/atomic_file.h"
#include "common/file_lock.h"
#include "runner/runs/clutter_run.h"
#include "runner/runs/report.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

Experiment SmallClutter() {
  const fs::path path = fs::temp_directory_path() / ("nasgrasp_clutter_run_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << "name: small_clutter\nseed: 21\ncrop_size: 288\n"
                         "detectors:\n  - {baseline: antipodal}\n  - {name: as_predicted, baseline: antipodal, planner: off}\n"
                         "camera: {noise: {enabled: true}}\n"
                         "clutter: {scenario: pile, objects: 3, set: [toy_block, carton, can], rounds: 3}\n"
                         "outputs: {strips: all}\n";
  return LoadExperiment(path.string());
}

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

// Every row of a run without its wall times.
std::vector<std::string> Rows(const ClutterRun& run) {
  std::vector<std::string> rows;
  for (auto r : run.rounds) {
    r.round_s = 0.0;
    rows.push_back(RoundCsvRow(r));
  }
  for (auto a : run.attempts) {
    a.trial.detect_s = a.trial.trial_s = 0.0;
    rows.push_back(AttemptCsvRow(a));
  }
  return rows;
}

TEST(ClutterRunTest, SameRoundsWhateverTheWorkersAndShards) {
  const Experiment ex = SmallClutter();
  const fs::path one = Fresh("nasgrasp_clutter_one"), two = Fresh("nasgrasp_clutter_two");
  RunExperiment(ex, RunOptions{one.string(), 1, false, 0, 1, false});
  RunExperiment(ex, RunOptions{two.string(), 2, false, 0, 1, false});
  const ClutterRun a = ReadClutterRun(one.string()), b = ReadClutterRun(two.string());
  ASSERT_EQ(a.rounds.size(), 6u);
  EXPECT_EQ(Rows(a), Rows(b));
  const fs::path s0 = Fresh("nasgrasp_clutter_s0"), s1 = Fresh("nasgrasp_clutter_s1"), merged = Fresh("nasgrasp_clutter_m");
  RunExperiment(ex, RunOptions{s0.string(), 1, false, 0, 2, false});
  RunExperiment(ex, RunOptions{s1.string(), 2, false, 1, 2, false});
  EXPECT_EQ(ReadClutterRun(s0.string()).rounds.size(), 3u);
  MergeRuns({s1.string(), s0.string()}, merged.string());
  EXPECT_EQ(Rows(ReadClutterRun(merged.string())), Rows(a));
  EXPECT_TRUE(fs::exists(one / "report.html"));
  EXPECT_TRUE(fs::exists(one / "strips" / "round_00000.png"));
}

TEST(ClutterRunTest, SummaryCountsGsrAndDrFromTheRounds) {
  const Experiment ex = SmallClutter();
  const fs::path dir = Fresh("nasgrasp_clutter_summary");
  RunExperiment(ex, RunOptions{dir.string(), 2, false, 0, 1, false});
  const ClutterRun run = ReadClutterRun(dir.string());
  const nlohmann::json s = nlohmann::json::parse(ReadWholeFile((dir / "summary.json").string()));
  for (const std::string d : {"antipodal", "as_predicted"}) {
    int placed = 0, cleared = 0, attempts = 0;
    for (const auto& r : run.rounds) {
      if (r.detector == d) placed += r.placed, cleared += r.cleared, attempts += r.attempts;
    }
    const auto& c = s["clutter"]["per_detector"][d];
    EXPECT_EQ(c["gsr"]["successes"].get<int>(), cleared) << d;
    EXPECT_EQ(c["gsr"]["n"].get<int>(), attempts) << d;
    EXPECT_EQ(c["dr"]["n"].get<int>(), placed) << d;
    EXPECT_EQ(c["rounds"].get<int>(), 3) << d;
    // The usual summary counts the same attempts, so the checks test the GSR.
    EXPECT_EQ(s["per_detector"][d]["trials"].get<int>(), attempts) << d;
    EXPECT_EQ(s["per_detector"][d]["successes"].get<int>(), cleared) << d;
  }
  EXPECT_FALSE(CheckAgainstBaseline(s, s).regressed);
  nlohmann::json better = s;
  better["successes"] = better["trials"];
  for (auto& [d, c] : better["per_detector"].items()) {
    c["successes"] = c["trials"].get<int>() + 40, c["trials"] = c["trials"].get<int>() + 40;
    for (auto& [o, oc] : c["per_object"].items()) oc["successes"] = c["successes"], oc["trials"] = c["trials"];
  }
  better["successes"] = better["trials"] = s["trials"].get<int>() + 80;
  EXPECT_TRUE(CheckAgainstBaseline(s, better).regressed);
  EXPECT_NO_THROW(CompareDetectors(s, "antipodal", "as_predicted"));
}

TEST(ClutterRunTest, AnUnfinishedRoundsAttemptsAreNotRead) {
  const fs::path dir = Fresh("nasgrasp_clutter_unfinished");
  fs::create_directories(dir / "parts");
  ClutterRoundRecord done;
  done.index = 0;
  done.detector = "antipodal";
  done.ended = "cleared";
  ClutterAttemptRecord a;
  a.round = 0;
  ClutterAttemptRecord b = a;
  b.round = 1;  // its round has no row yet: killed before it finished
  WriteRoundsCsv((dir / "rounds.csv").string(), {done});
  WriteAttemptsCsv((dir / "parts" / "s0_w0_attempts.csv").string(), {a, b});
  const ClutterRun run = ReadClutterRun(dir.string());
  ASSERT_EQ(run.rounds.size(), 1u);
  ASSERT_EQ(run.attempts.size(), 1u);
  EXPECT_EQ(run.attempts[0].round, 0);
  EXPECT_TRUE(IsClutterRunFolder(dir.string()));
  EXPECT_FALSE(IsClutterRunFolder((dir / "parts").string()));
}

TEST(ClutterRunTest, KilledRunResumesWithEveryRoundOnce) {
  const Experiment ex = SmallClutter();
  const fs::path dir = Fresh("nasgrasp_clutter_killed");
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // the run and its workers form one group, killed together
    RunExperiment(ex, RunOptions{dir.string(), 2, false, 0, 1, false});
    _exit(0);
  }
  // Kill the run once an attempt is on disk: mid-round, before every round is done.
  auto attempts_on_disk = [&] {
    std::size_t n = 0;
    if (!fs::is_directory(dir / "parts")) return n;
    for (const auto& e : fs::directory_iterator(dir / "parts")) {
      if (e.path().string().find("_attempts.csv") != std::string::npos) n += ReadWholeFile(e.path().string()).size();
    }
    return n;
  };
  for (int k = 0; k < 1200 && attempts_on_disk() == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  for (int k = 0; k < 200; ++k) {
    try {
      const FolderLock probe(dir.string());
      break;
    } catch (const std::runtime_error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  const ClutterRun killed = ReadClutterRun(dir.string());
  const std::size_t partial = killed.rounds.size();
  ASSERT_LT(partial, 6u) << "the kill came after the run had finished: nothing was left to resume";
  for (const auto& a : killed.attempts) EXPECT_LT(a.round, 6);
  const auto resumed = RunExperiment(ex, RunOptions{dir.string(), 2, true, 0, 1, false});
  const ClutterRun run = ReadClutterRun(dir.string());
  ASSERT_EQ(run.rounds.size(), 6u);
  std::set<std::pair<int, int>> steps;
  for (const auto& a : run.attempts) EXPECT_TRUE(steps.insert({a.round, a.step}).second) << "attempt twice";
  const fs::path whole = Fresh("nasgrasp_clutter_whole");
  RunExperiment(ex, RunOptions{whole.string(), 1, false, 0, 1, false});
  EXPECT_EQ(Rows(run), Rows(ReadClutterRun(whole.string())));
  // Resuming a finished folder with another experiment is refused, naming the field.
  Experiment other = ex;
  other.clutter->rounds = 4;
  try {
    RunExperiment(other, RunOptions{dir.string(), 1, true, 0, 1, false});
    ADD_FAILURE() << "another experiment resumed in the folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("clutter.rounds"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nasgrasp
