// Clutter rounds (runner/clutter/clutter_round.h): the stop rules, the plan (every detector faces
// the same scene), and a real round's bookkeeping: placed, cleared, attempts, objects left after
// each attempt, why it ended, and the same rows when the round runs again.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "runner/clutter/clutter_round.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

Experiment SmallClutter(const std::string& scenario) {
  const fs::path path = fs::temp_directory_path() / ("nasgrasp_clutter_round_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << "name: small_clutter\nseed: 9\ncrop_size: 288\n"
                         "detectors:\n  - {baseline: antipodal}\n  - {name: other, baseline: antipodal, planner: off}\n"
                         "camera: {noise: {enabled: true}}\n"
                         "clutter: {scenario: " << scenario << ", objects: 4, set: [toy_block, carton, can], rounds: 2, seeds: 2}\n";
  return LoadExperiment(path.string());
}

TEST(ClutterRoundTest, StopRules) {
  ExperimentClutter c;  // 2 failures in a row, 15 attempts
  EXPECT_EQ(RoundEnd(c, 0, 0, 3), "cleared");
  EXPECT_EQ(RoundEnd(c, 0, 2, 15), "cleared");  // an empty workspace ends it whatever else holds
  EXPECT_EQ(RoundEnd(c, 2, 2, 4), "failures");
  EXPECT_EQ(RoundEnd(c, 2, 1, 4), "");
  EXPECT_EQ(RoundEnd(c, 2, 1, 15), "attempts");
  c.max_failures = 3;
  EXPECT_EQ(RoundEnd(c, 2, 2, 4), "");
}

TEST(ClutterRoundTest, EveryDetectorFacesTheSameScenes) {
  const Experiment ex = SmallClutter("pile");
  const auto plan = PlanClutterRounds(ex);
  ASSERT_EQ(plan.size(), 8u);  // 2 seeds x 2 rounds x 2 detectors
  EXPECT_EQ(ex.TrialCount(), 8);
  for (std::size_t i = 0; i < plan.size(); i += 2) {
    EXPECT_EQ(plan[i].index, static_cast<int>(i));
    EXPECT_EQ(plan[i].detector, 0);
    EXPECT_EQ(plan[i + 1].detector, 1);
    EXPECT_EQ(plan[i].seed, plan[i + 1].seed);
    if (i >= 2) EXPECT_NE(plan[i].seed, plan[i - 2].seed);
  }
  EXPECT_EQ(plan[4].seed_index, 1);
  EXPECT_EQ(plan[4].round, 0);
}

void ExpectConsistentBookkeeping(const ExperimentClutter& c, const ClutterRoundResult& result) {
  const ClutterRoundRecord& round = result.round;
  ASSERT_FALSE(result.attempts.empty());
  EXPECT_EQ(result.attempts.front().objects_left, round.placed);
  int executed = 0, successes = 0, failures_in_a_row = 0, left = round.placed;
  for (std::size_t k = 0; k < result.attempts.size(); ++k) {
    const ClutterAttemptRecord& a = result.attempts[k];
    EXPECT_EQ(a.step, static_cast<int>(k));
    EXPECT_EQ(a.objects_left, left) << "step " << k;
    if (!a.trial.detected) {
      EXPECT_EQ(k + 1, result.attempts.size()) << "a step without a grasp ends the round";
      EXPECT_EQ(round.ended, "no_grasp");
      continue;
    }
    ++executed;
    successes += a.trial.success;
    failures_in_a_row = a.trial.success ? 0 : failures_in_a_row + 1;
    left -= a.trial.success + a.pushed_out;
    if (a.trial.reason == FailureReason::kDoubleLift) left -= 1;  // both lifted objects left the table
  }
  EXPECT_EQ(round.attempts, executed);
  EXPECT_EQ(round.cleared, successes);
  if (round.ended != "no_grasp" && round.ended != "unstable") {
    EXPECT_EQ(RoundEnd(c, std::max(0, left), failures_in_a_row, executed), round.ended);
  }
}

TEST(ClutterRoundTest, RoundsKeepTheirBooksAndRunTheSameTwice) {
  for (const std::string scenario : {"pile", "packed"}) {
    const Experiment ex = SmallClutter(scenario);
    ClutterWorker worker(ex);
    const auto plan = PlanClutterRounds(ex);
    int attempts = 0;
    for (int i = 0; i < 4; ++i) {
      const ClutterRoundResult a = worker.Run(plan[i], "");
      SCOPED_TRACE(scenario + " round " + std::to_string(i) + " ended " + a.round.ended);
      EXPECT_GE(a.round.placed, 1);
      EXPECT_LE(a.round.placed, 4);
      ExpectConsistentBookkeeping(*ex.clutter, a);
      attempts += a.round.attempts;
      if (i > 0) continue;
      const ClutterRoundResult b = worker.Run(plan[i], "");
      ASSERT_EQ(a.attempts.size(), b.attempts.size());
      for (std::size_t k = 0; k < a.attempts.size(); ++k) {
        ClutterAttemptRecord x = a.attempts[k], y = b.attempts[k];
        x.trial.detect_s = x.trial.trial_s = y.trial.detect_s = y.trial.trial_s = 0.0;
        EXPECT_EQ(AttemptCsvRow(x), AttemptCsvRow(y));
      }
    }
    EXPECT_GT(attempts, 0) << scenario << ": no grasp was ever executed";
  }
}

}  // namespace
}  // namespace nasgrasp
