// attempts.csv and rounds.csv rows (runner/clutter/clutter_record.h): what is written reads back,
// a row cut off by a kill is dropped, and a malformed row is refused naming the file and column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "runner/clutter/clutter_record.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

ClutterAttemptRecord Attempt() {
  ClutterAttemptRecord a;
  a.round = 7;
  a.step = 2;
  a.objects_left = 3;
  a.pushed_out = 1;
  a.trial.index = 7 * ClutterAttemptRecord::kMaxSteps + 2;
  a.trial.detector = "model_ii";
  a.trial.object = "mug";
  a.trial.detected = true;
  a.trial.reason = FailureReason::kDoubleLift;
  a.trial.detail = "lifted 2 objects at once";
  a.trial.command.p_WT = Eigen::Vector3d(0.51, -0.02, 0.03);
  return a;
}

ClutterRoundRecord Round() {
  ClutterRoundRecord r;
  r.index = 7;
  r.detector = "model_ii";
  r.seed_index = 1;
  r.round = 3;
  r.seed = 18446744073709551557ULL;
  r.placed = 5;
  r.cleared = 4;
  r.attempts = 6;
  r.ended = "failures";
  r.round_s = 1.25;
  return r;
}

TEST(ClutterRecordTest, RowsReadBackToWhatWasWritten) {
  const ClutterAttemptRecord a = ParseAttemptCsvRow(AttemptCsvRow(Attempt()), "here");
  EXPECT_EQ(AttemptCsvRow(a), AttemptCsvRow(Attempt()));
  EXPECT_EQ(a.round, 7);
  EXPECT_EQ(a.step, 2);
  EXPECT_EQ(a.objects_left, 3);
  EXPECT_EQ(a.pushed_out, 1);
  EXPECT_EQ(a.trial.reason, FailureReason::kDoubleLift);
  EXPECT_EQ(a.trial.object, "mug");
  const ClutterRoundRecord r = ParseRoundCsvRow(RoundCsvRow(Round()), "here");
  EXPECT_EQ(RoundCsvRow(r), RoundCsvRow(Round()));
  EXPECT_EQ(r.seed, 18446744073709551557ULL);
  EXPECT_EQ(r.ended, "failures");
}

TEST(ClutterRecordTest, FilesKeepCompleteRowsOnly) {
  const std::string dir = (std::filesystem::temp_directory_path() / "nasgrasp_clutter_record_test").string();
  std::filesystem::create_directories(dir);
  WriteAttemptsCsv(dir + "/attempts.csv", {Attempt()});
  WriteRoundsCsv(dir + "/rounds.csv", {Round()});
  std::ofstream(dir + "/rounds.csv", std::ios::app) << "8,model_ii,1,4,9";  // cut off by a kill
  std::map<std::pair<int, int>, ClutterAttemptRecord> attempts;
  std::map<int, ClutterRoundRecord> rounds;
  ReadAttemptRows(dir + "/attempts.csv", &attempts);
  ReadRoundRows(dir + "/rounds.csv", &rounds);
  ASSERT_EQ(attempts.size(), 1u);
  EXPECT_TRUE(attempts.count({7, 2}));
  ASSERT_EQ(rounds.size(), 1u);
  EXPECT_TRUE(rounds.count(7));
}

TEST(ClutterRecordTest, MalformedRowsNameTheColumn) {
  std::string row = RoundCsvRow(Round());
  EXPECT_THAT(ErrorOf([&] { ParseRoundCsvRow(row.replace(row.find("failures"), 8, "bored"), "f.csv:3"); }),
              HasSubstr("f.csv:3: malformed round row: column ended = 'bored'"));
  EXPECT_THAT(ErrorOf([] { ParseRoundCsvRow("x,model_ii,1,3,9,5,4,6,failures,1.0", "f.csv:2"); }),
              HasSubstr("column index = 'x'"));
  EXPECT_THAT(ErrorOf([] { ParseAttemptCsvRow("7,2,three,0," + TrialCsvRow(TrialRecord{}), "a.csv:5"); }),
              HasSubstr("a.csv:5: malformed row: column objects_left = 'three'"));
  EXPECT_THAT(ErrorOf([] { ParseAttemptCsvRow("7,2", "a.csv:6"); }), HasSubstr("a.csv:6: malformed attempt row"));
}

}  // namespace
}  // namespace nasgrasp
