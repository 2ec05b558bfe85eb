// A run's calibration (runner/runs/calibration_report.h): only executed, scored grasps count; the
// summary carries the figures of common/calibration.h for each detector; the diagram is written
// for a detector with scores and not for one without.

#include "runner/runs/calibration_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "runner/runs/report.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

TrialRecord Trial(const std::string& detector, double score, bool success, FailureReason reason) {
  TrialRecord r;
  r.detector = detector;
  r.object = "box";
  r.detected = reason != FailureReason::kNoGrasp;
  r.grasp.quality = score;
  r.success = success;
  r.reason = success ? FailureReason::kNone : reason;
  return r;
}

std::vector<TrialRecord> Records() {
  return {Trial("net", 0.9, true, FailureReason::kNone),     Trial("net", 0.5, false, FailureReason::kMissed),
          Trial("net", 0.3, true, FailureReason::kNone),     Trial("net", 0.1, false, FailureReason::kSlipped),
          Trial("net", 0.8, false, FailureReason::kNoGrasp),  // nothing executed: not scored
          Trial("hint", std::nan(""), true, FailureReason::kNone)};
}

TEST(CalibrationReport, OnlyExecutedScoredGraspsCount) {
  const nlohmann::json summary = Summarize(Records(), "cal");
  const nlohmann::json& net = summary["per_detector"]["net"]["calibration"];
  EXPECT_EQ(net["scored_trials"], 4);
  EXPECT_DOUBLE_EQ(net["auroc"].get<double>(), 0.75);  // tests/common/calibration_test.cc's example
  EXPECT_NEAR(net["ece"].get<double>(), 0.35, 1e-12);
  EXPECT_EQ(net["bins"].size(), 10u);
  const nlohmann::json& hint = summary["per_detector"]["hint"]["calibration"];
  EXPECT_EQ(hint["scored_trials"], 0);
  EXPECT_TRUE(hint["ece"].is_null());
  EXPECT_TRUE(hint["auroc"].is_null());
}

TEST(CalibrationReport, TheDiagramIsDrawnForScoredDetectorsOnly) {
  const fs::path dir = fs::temp_directory_path() / ("nasgrasp_calibration_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::vector<TrialRecord> net, hint;
  for (const auto& r : Records()) (r.detector == "net" ? net : hint).push_back(r);
  EXPECT_EQ(WriteReliabilityDiagram(dir.string(), "hint", hint), "");
  EXPECT_FALSE(fs::exists(dir / "calibration_hint.png"));
  ASSERT_EQ(WriteReliabilityDiagram(dir.string(), "net", net), "calibration_net.png");
  const cv::Mat image = cv::imread((dir / "calibration_net.png").string());
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 500);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
