#include "sim/robot/trajectory.h"

#include <gtest/gtest.h>

namespace nasgrasp {
namespace {

TEST(TrajectoryTest, QuinticStartsAndEndsAtRest) {
  QuinticScaling s{2.0};
  EXPECT_DOUBLE_EQ(s.s(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.s(2.0), 1.0);
  EXPECT_DOUBLE_EQ(s.s_dot(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.s_dot(2.0), 0.0);
  EXPECT_NEAR(s.s(1.0), 0.5, 1e-12);
  EXPECT_NEAR(s.s_dot(1.0), QuinticScaling::kPeakRate / 2.0, 1e-12);
}

TEST(TrajectoryTest, JointMoveKeepsBelowTheSpeedFraction) {
  JointVector a = JointVector::Zero();
  JointVector b = JointVector::Zero();
  b[2] = 1.0;
  const JointMove move(a, b, JointVector::Constant(M_PI), 0.5, 0.0);
  double peak = 0.0;
  for (double t = 0; t <= move.duration_s(); t += 1e-3) peak = std::max(peak, move.qd(t)[2]);
  EXPECT_NEAR(peak, 0.5 * M_PI, 1e-3);
  EXPECT_NEAR(move.q(move.duration_s())[2], 1.0, 1e-12);
}

TEST(TrajectoryTest, TopDownPosePointsDownWithClosingDirectionAtYaw) {
  const Eigen::Isometry3d X = TopDownPose({0.1, 0.2, 0.3}, M_PI / 2);
  EXPECT_NEAR(X.linear().col(2).z(), -1.0, 1e-12);
  EXPECT_NEAR(X.linear().col(1).y(), 1.0, 1e-12);
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

TEST(TrajectoryTest, CartesianLineIsStraight) {
  const CartesianLine line(TopDownPose({0.5, 0, 0.3}, 0), TopDownPose({0.5, 0, 0.05}, 0), 0.5, 0);
  for (double t = 0; t <= line.duration_s(); t += 0.05) {
    EXPECT_NEAR(line.X_WT(t).translation().x(), 0.5, 1e-12);
  }
  EXPECT_NEAR(line.X_WT(line.duration_s()).translation().z(), 0.05, 1e-12);
}

}  // namespace
}  // namespace nasgrasp
