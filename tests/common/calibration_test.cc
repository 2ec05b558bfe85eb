// The calibration figures (common/calibration.h) on records whose answers are worked out by hand.

#include "common/calibration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nasgrasp {
namespace {

TEST(Calibration, AHandWorkedExample) {
  // Successes at 0.9 and 0.3, failures at 0.5 and 0.1. AUROC: of the 4 success-failure pairs the
  // success scores higher in 3 (0.9 > 0.5, 0.9 > 0.1, 0.3 > 0.1): 0.75. ECE: each trial is alone
  // in its bin, |1 - 0.9| + |1 - 0.3| + |0 - 0.5| + |0 - 0.1| = 1.4, over 4 trials: 0.35.
  const Calibration c = Calibrate({{0.9, true}, {0.5, false}, {0.3, true}, {0.1, false}});
  EXPECT_EQ(c.trials, 4);
  EXPECT_DOUBLE_EQ(c.auroc, 0.75);
  EXPECT_NEAR(c.ece, 0.35, 1e-12);
  ASSERT_EQ(c.bins.size(), 10u);
  EXPECT_EQ(c.bins[9].count, 1);
  EXPECT_EQ(c.bins[9].successes, 1);
  EXPECT_DOUBLE_EQ(c.bins[9].mean_score, 0.9);
  EXPECT_EQ(c.bins[0].count, 0);
  // Of 4 trials, skipping 0-20 % skips none (2 of 4 succeed); 30 % skips the 0.1 failure (2 of
  // 3); 50 % also the 0.3 success (1 of 2); 80 % also the 0.5 failure (1 of 1).
  ASSERT_EQ(c.selective.size(), 10u);
  EXPECT_DOUBLE_EQ(c.selective[0].success_rate, 0.5);
  EXPECT_DOUBLE_EQ(c.selective[3].skipped, 0.25);
  EXPECT_DOUBLE_EQ(c.selective[3].success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.selective[5].success_rate, 0.5);
  EXPECT_DOUBLE_EQ(c.selective[8].skipped, 0.75);
  EXPECT_DOUBLE_EQ(c.selective[8].success_rate, 1.0);
}

TEST(Calibration, PerfectRankingAndTiesAndOneClass) {
  EXPECT_DOUBLE_EQ(Calibrate({{0.95, true}, {0.05, false}}).auroc, 1.0);
  EXPECT_NEAR(Calibrate({{0.95, true}, {0.05, false}}).ece, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(Calibrate({{0.05, true}, {0.95, false}}).auroc, 0.0);
  // One score for all, half succeed: no information (0.5), and calibrated (0).
  const Calibration flat = Calibrate({{0.5, true}, {0.5, false}, {0.5, true}, {0.5, false}});
  EXPECT_DOUBLE_EQ(flat.auroc, 0.5);
  EXPECT_DOUBLE_EQ(flat.ece, 0.0);
  EXPECT_TRUE(std::isnan(Calibrate({{0.7, true}, {0.2, true}}).auroc));
  EXPECT_TRUE(std::isnan(Calibrate({}).ece));
  // A score above 1 is clipped for the bins: 1.7 counts as 1.0, calibrated for a success.
  EXPECT_DOUBLE_EQ(Calibrate({{1.7, true}}).ece, 0.0);
  EXPECT_THROW(Calibrate({{std::nan(""), true}}), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
