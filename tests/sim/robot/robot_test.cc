#include "sim/robot/robot.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/robot/grasp_executor.h"
#include "sim/physics/primitive_object.h"

namespace nasgrasp {
namespace {

TEST(RobotTest, SimulatedFlangeMatchesDhForwardKinematics) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    robot.ResetArm(q);
    const Eigen::Isometry3d X_sim = robot.X_WF();
    const Eigen::Isometry3d X_dh = robot.kinematics().Forward(q);
    EXPECT_LT((X_sim.translation() - X_dh.translation()).norm(), 1e-5) << q.transpose();
    EXPECT_LT(Eigen::AngleAxisd(X_sim.linear().transpose() * X_dh.linear()).angle(), 1e-5);
  }
}

TEST(RobotTest, TcpSitsBetweenThePads) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  EXPECT_NEAR(robot.X_FT().translation().z(), 0.13, 1e-12);
  EXPECT_NEAR(robot.Opening(), 0.085, 1e-9);
  EXPECT_EQ(robot.fingers().size(), 2u);
}

TEST(RobotTest, ArmHoldsItsPoseAgainstGravity) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  const JointVector q_home = MoveToHome(&robot, GraspSequenceConfig{});
  for (int k = 0; k < 480; ++k) {
    robot.CommandArm(q_home, JointVector::Zero());
    ASSERT_FALSE(world.Step().has_value());
  }
  EXPECT_LT((robot.ArmPositions() - q_home).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(robot.X_WT().translation().z(), GraspSequenceConfig{}.home_p_WT.z(), 1e-3);
}

TEST(RobotTest, MotorsRespectTheVelocityLimitWhenAskedToJump) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  const JointVector q_home = MoveToHome(&robot, GraspSequenceConfig{});
  JointVector far = q_home;
  far[0] += 1.5;
  double fastest = 0.0;
  for (int k = 0; k < 240; ++k) {
    // A step change of the reference with zero feed-forward: the motor saturates at its torque.
    robot.CommandArm(far, JointVector::Zero());
    ASSERT_FALSE(world.Step().has_value());
    fastest = std::max(fastest, std::abs(robot.ArmVelocities()[0]));
  }
  EXPECT_GT(fastest, 0.1);
  // Even a step change of the reference never drives a joint past its pi rad/s limit.
  EXPECT_LT(fastest, M_PI * 1.05);
}

TEST(RobotTest, GearKeepsFingersSymmetricWhileClosing) {
  World world;
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  const JointVector q_home = MoveToHome(&robot, GraspSequenceConfig{});
  double worst = 0.0;
  for (int k = 0; k < 240; ++k) {
    robot.CommandArm(q_home, JointVector::Zero());
    robot.CommandGripper(-0.08, 40.0);
    ASSERT_FALSE(world.Step().has_value());
    worst = std::max(worst, std::abs(robot.FingerAsymmetry()));
  }
  EXPECT_LT(robot.Opening(), 0.001);  // closed on nothing
  EXPECT_LT(worst, 5e-4);
}

TEST(RobotTest, RejectsForceLimitOutOfRange) {
  World world;
  RobotConfig config;
  config.gripper.force_limit_n = 400.0;
  EXPECT_THROW(Robot(&world, config, JointVector::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
