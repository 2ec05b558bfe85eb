// The rectangle metric: exact rotated-rectangle IoU, angle differences modulo 180 degrees, and
// what a perfect and an off-object prediction score.

#include <gtest/gtest.h>

#include <cmath>

#include "model/grasp_rectangle.h"
#include "common/statistics.h"

namespace nasgrasp {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(GraspRectangleTest, IouOfShiftedSquaresIsHandComputed) {
  // Two 10 x 10 squares, one shifted by 5 px: intersection 50, union 150.
  const GraspRectangle a{0, 0, 0, 10, 10}, b{5, 0, 0, 10, 10};
  EXPECT_NEAR(RectangleIoU(a, b), 50.0 / 150.0, 1e-12);
}

TEST(GraspRectangleTest, IouOfCrossedRectanglesIsHandComputed) {
  // 20 x 10 and the same turned by 90 degrees about the same centre: intersection 10 x 10 = 100,
  // union 200 + 200 - 100 = 300.
  const GraspRectangle a{50, 50, 0, 20, 10}, b{50, 50, 90 * kDeg, 20, 10};
  EXPECT_NEAR(RectangleIoU(a, b), 100.0 / 300.0, 1e-9);
  // A square turned by 45 degrees inside another: side s, the octagon of overlap has area
  // 2 (sqrt 2 - 1) s^2 ... for unit squares 0.828427; IoU = 0.828427 / (2 - 0.828427).
  const GraspRectangle c{0, 0, 0, 1, 1}, d{0, 0, 45 * kDeg, 1, 1};
  const double inter = 2.0 * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(RectangleIoU(c, d), inter / (2.0 - inter), 1e-9);
}

TEST(GraspRectangleTest, AnglesCompareModulo180) {
  EXPECT_NEAR(GraspAngleDifference(89 * kDeg, -89 * kDeg), 2 * kDeg, 1e-12);
  EXPECT_NEAR(GraspAngleDifference(10 * kDeg, 190 * kDeg), 0.0, 1e-12);
  EXPECT_NEAR(GraspAngleDifference(0, 90 * kDeg), 90 * kDeg, 1e-12);
}

TEST(GraspRectangleTest, CornersRoundTrip) {
  const GraspRectangle r{120.5, 80.25, 35 * kDeg, 60, 20};
  const GraspRectangle back = GraspRectangle::FromCorners(r.Corners());
  EXPECT_NEAR(back.u, r.u, 1e-9);
  EXPECT_NEAR(back.v, r.v, 1e-9);
  EXPECT_NEAR(back.angle_rad, r.angle_rad, 1e-9);
  EXPECT_NEAR(back.opening_px, 60, 1e-9);
  EXPECT_NEAR(back.jaw_px, 20, 1e-9);
  // Angle convention: counter-clockwise as seen, so the second corner is up-right of the first.
  const auto c = r.Corners();
  EXPECT_GT(c[1].u, c[0].u);
  EXPECT_LT(c[1].v, c[0].v);
}

TEST(GraspRectangleTest, PerfectPredictionScoresOneOffObjectScoresZero) {
  const std::vector<GraspRectangle> truths{{100, 100, 20 * kDeg, 50, 20}, {140, 90, -60 * kDeg, 40, 20}};
  double iou = 0.0;
  EXPECT_TRUE(MatchesAny(truths[1], truths, {}, &iou));
  EXPECT_NEAR(iou, 1.0, 1e-12);
  EXPECT_FALSE(MatchesAny({300, 300, 20 * kDeg, 50, 20}, truths, {}, &iou));  // off the object
  EXPECT_EQ(iou, 0.0);
  // Right place, wrong angle (> 30 degrees from both truths) fails; 25 degrees off passes.
  EXPECT_FALSE(MatchesAny({100, 100, 60 * kDeg, 50, 20}, truths));
  EXPECT_TRUE(MatchesAny({100, 100, 45 * kDeg, 50, 20}, truths));
}

TEST(StatisticsTest, PairedTTestMatchesAHandComputedCase) {
  // Differences 1, 2, 3, 4: mean 2.5, sd 1.2910, t = 2.5 / (1.2910 / 2) = 3.873, dof 3,
  // two-sided p = 0.0305 (tables).
  const TTestResult r = PairedTTest({2, 4, 6, 8}, {1, 2, 3, 4});
  EXPECT_NEAR(r.t, 3.8730, 1e-3);
  EXPECT_EQ(r.dof, 3);
  EXPECT_NEAR(r.p_two_sided, 0.0305, 5e-4);
  EXPECT_NEAR(StudentTCdf(0.0, 5), 0.5, 1e-12);
  EXPECT_NEAR(StudentTCdf(2.015, 5), 0.95, 1e-3);
  const MeanStd m = ComputeMeanStd({1, 2, 3, 4});
  EXPECT_NEAR(m.mean, 2.5, 1e-12);
  EXPECT_NEAR(m.std, 1.2910, 1e-4);
}

}  // namespace
}  // namespace nasgrasp
