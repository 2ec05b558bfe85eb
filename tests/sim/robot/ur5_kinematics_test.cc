#include "sim/robot/ur5_kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace nasgrasp {
namespace {

double RotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(Ur5KinematicsTest, ZeroPoseMatchesHandComputedDh) {
  // All joints at zero: the arm lies along -X; the flange is at
  // (a2 + a3, -(d4 + d6), d1 - d5), with Z pointing along -Y.
  Ur5Kinematics kinematics;
  const Eigen::Isometry3d X_BF = kinematics.Forward(JointVector::Zero());
  EXPECT_NEAR(X_BF.translation().x(), -0.425 - 0.39225, 1e-12);
  EXPECT_NEAR(X_BF.translation().y(), -(0.10915 + 0.0823), 1e-12);
  EXPECT_NEAR(X_BF.translation().z(), 0.089159 - 0.09465, 1e-12);
  EXPECT_NEAR(X_BF.linear().col(2).y(), -1.0, 1e-12);
}

TEST(Ur5KinematicsTest, RoundTripOnThousandRandomPoses) {
  Ur5Kinematics kinematics;
  JointLimits limits;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int checked = 0;
  while (checked < 1000) {
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    if (std::abs(std::sin(q[4])) < 1e-3) continue;  // skip the wrist singularity
    const Eigen::Isometry3d X_BF = kinematics.Forward(q);
    const auto solutions = kinematics.InverseAll(X_BF);
    ASSERT_FALSE(solutions.empty()) << "reachable pose reported unreachable, q=" << q.transpose();
    EXPECT_LE(solutions.size(), 8u);
    bool found_original = false;
    for (const auto& s : solutions) {
      const Eigen::Isometry3d X = kinematics.Forward(s);
      EXPECT_LT((X.translation() - X_BF.translation()).norm(), 1e-6);
      EXPECT_LT(RotationError(X, X_BF), 1e-6);
      EXPECT_TRUE(limits.Contains(s));
      const auto unwrapped = UnwrapTowards(s, q, limits);
      if (unwrapped && (*unwrapped - q).cwiseAbs().maxCoeff() < 1e-6) found_original = true;
    }
    EXPECT_TRUE(found_original) << "q=" << q.transpose();
    const auto closest = kinematics.InverseClosest(X_BF, q, limits);
    ASSERT_TRUE(closest.has_value());
    EXPECT_LT((*closest - q).cwiseAbs().maxCoeff(), 1e-6);
    ++checked;
  }
}

TEST(Ur5KinematicsTest, GenericPoseHasEightSolutions) {
  Ur5Kinematics kinematics;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.6, -1.4, 0.5;
  EXPECT_EQ(kinematics.InverseAll(kinematics.Forward(q)).size(), 8u);
}

TEST(Ur5KinematicsTest, OutOfReachPoseIsUnreachable) {
  Ur5Kinematics kinematics;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  X_BF.translation() = Eigen::Vector3d(1.6, 0.0, 0.2);
  X_BF.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(kinematics.InverseAll(X_BF).empty());
  EXPECT_FALSE(kinematics.InverseClosest(X_BF, JointVector::Zero(), JointLimits{}).has_value());
  // Straight above the base, inside the shoulder-offset cylinder: also unreachable.
  X_BF.translation() = Eigen::Vector3d(0.0, 0.05, 0.5);
  EXPECT_TRUE(kinematics.InverseAll(X_BF).empty());
}

TEST(Ur5KinematicsTest, ClosestSolutionRespectsJointLimits) {
  Ur5Kinematics kinematics;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.6, -1.4, 0.5;
  const Eigen::Isometry3d X_BF = kinematics.Forward(q);
  JointLimits tight;
  tight.lower = q - JointVector::Constant(0.01);
  tight.upper = q + JointVector::Constant(0.01);
  const auto inside = kinematics.InverseClosest(X_BF, JointVector::Zero(), tight);
  ASSERT_TRUE(inside.has_value());
  EXPECT_TRUE(tight.Contains(*inside));
  // Limits that exclude every solution's base angle: unreachable within limits.
  JointLimits narrow_base;
  narrow_base.lower[0] = -0.1;
  narrow_base.upper[0] = 0.1;
  for (const auto& s : kinematics.InverseAll(X_BF)) {
    ASSERT_FALSE(UnwrapTowards(s, q, narrow_base).has_value()) << "test premise broken";
  }
  EXPECT_FALSE(kinematics.InverseClosest(X_BF, q, narrow_base).has_value());
}

TEST(Ur5KinematicsTest, UnwrapMovesByWholeTurnsOnly) {
  JointLimits limits;
  JointVector q = JointVector::Zero();
  q[5] = 3.0;
  JointVector reference = JointVector::Zero();
  reference[5] = -3.0;
  const auto unwrapped = UnwrapTowards(q, reference, limits);
  ASSERT_TRUE(unwrapped.has_value());
  EXPECT_NEAR((*unwrapped)[5], 3.0 - 2.0 * M_PI, 1e-12);
}

}  // namespace
}  // namespace nasgrasp
