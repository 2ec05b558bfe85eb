#include "sim/trial/gripper_labeller.h"

#include <gtest/gtest.h>

#include "sim/robot/trajectory.h"

namespace nasgrasp {
namespace {

ObjectSpec Primitive(const std::string& shape) {
  ObjectSpec spec;
  spec.name = shape;
  spec.category = "primitive";
  spec.primitive = DefaultPrimitive(shape);
  return spec;
}

GraspCommand Command(const Eigen::Vector3d& p_WT, double yaw) {
  GraspCommand command;
  command.p_WT = p_WT;
  command.yaw = yaw;
  command.width_m = 0.08;
  return command;
}

TEST(FloatingGripperTest, HoldsTheTcpWhereItIsPutAndFollowsAReference) {
  World world;
  const Eigen::Isometry3d X_WT = TopDownPose({0.5, 0.1, 0.3}, 0.4);
  FloatingGripper gripper(&world, RobotConfig{}, GantryConfig{}, X_WT);
  for (int k = 0; k < 120; ++k) {
    gripper.HoldTcp();
    ASSERT_FALSE(world.Step());
  }
  EXPECT_LT((gripper.X_WT().translation() - X_WT.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(gripper.X_WT().linear().transpose() * X_WT.linear()).angle(), 1e-3);
  EXPECT_NEAR(gripper.Opening(), RobotConfig{}.gripper.stroke_m, 1e-3);
  // 5 cm down in 0.5 s, a quarter turn: it arrives within 2 mm.
  const Eigen::Isometry3d X_goal = TopDownPose({0.5, 0.1, 0.25}, 0.4 + M_PI / 2);
  const CartesianLine line(X_WT, X_goal, 0.2, 0.5);
  const double dt = world.time_step_s();
  for (int k = 1; k * dt <= line.duration_s() + 0.2; ++k) {
    ASSERT_FALSE(gripper.CommandTcp(line.X_WT(std::min(k * dt, line.duration_s())), dt));
    ASSERT_FALSE(world.Step());
  }
  EXPECT_LT((gripper.X_WT().translation() - X_goal.translation()).norm(), 2e-3);
  EXPECT_LT(Eigen::AngleAxisd(gripper.X_WT().linear().transpose() * X_goal.linear()).angle(), 0.01);
}

TEST(GripperLabellerTest, CentredGraspOnACubeSucceedsAndOneBesideItMisses) {
  const GripperLabeller labeller(LabellerConfig{}, Primitive("box"), ObjectPlacement{});
  ASSERT_FALSE(labeller.problem());
  const TrialResult good = labeller.Label(Command({0.5, 0.0, 0.025}, 0.0));
  EXPECT_TRUE(good.grasp.success) << good.grasp.detail;
  // At the force limit (40 N per pad); closing at 0.25 m/s the pads overshoot it when they
  // strike the cube (50 N on this one; 0.15 m/s stayed within 8 N).
  EXPECT_GT(good.grasp.max_grip_force_n, 32.0);
  EXPECT_LT(good.grasp.max_grip_force_n, 1.3 * 40.0);
  EXPECT_NEAR(good.grasp.final_opening_m, 0.05, 0.003);
  const TrialResult beside = labeller.Label(Command({0.5, 0.12, 0.025}, 0.0));
  EXPECT_EQ(beside.grasp.reason, FailureReason::kMissed) << beside.grasp.detail;
  const TrialResult too_low = labeller.Label(Command({0.5, 0.0, 0.0}, 0.0));
  EXPECT_EQ(too_low.grasp.reason, FailureReason::kCollision) << too_low.grasp.detail;
  const TrialResult on_top = labeller.Label(Command({0.5 - 0.042, 0.0, 0.025}, 0.0));
  EXPECT_EQ(on_top.grasp.reason, FailureReason::kCollision) << on_top.grasp.detail;
}

TEST(GripperLabellerTest, ALabelDoesNotDependOnTheCandidatesBeforeIt) {
  const GripperLabeller labeller(LabellerConfig{}, Primitive("cylinder"), ObjectPlacement{});
  const GraspCommand a = Command({0.5, 0.0, 0.07}, 0.3), b = Command({0.51, 0.01, 0.07}, 1.2);
  const TrialResult first = labeller.Label(a);
  labeller.Label(b);
  const TrialResult again = labeller.Label(a);
  EXPECT_TRUE(first.grasp.success) << first.grasp.detail;
  EXPECT_EQ(first.grasp.steps, again.grasp.steps);
  EXPECT_EQ(first.grasp.lift_height_m, again.grasp.lift_height_m);
  EXPECT_EQ(first.p_WO_final, again.p_WO_final);
}

// The labeller ends its close on the fingers' mean speed over 12 steps
// (GripperConfig::stall_on_mean_speed), so a speed flickering around the threshold no longer
// restarts the count: it stops no later than the trials' every-step rule, and the grip it leaves
// holds about as well. A rule that never fired would run every close to the 1.5 s timeout.
TEST(GripperLabellerTest, TheMeanSpeedStallEndsTheCloseNoLaterAndHolds) {
  ASSERT_TRUE(LabellerConfig{}.robot.gripper.stall_on_mean_speed);
  LabellerConfig every_step;
  every_step.robot.gripper.stall_on_mean_speed = false;
  const std::vector<std::pair<std::string, Eigen::Vector3d>> cases{
      {"box", {0.5, 0.0, 0.025}}, {"cylinder", {0.5, 0.0, 0.07}}, {"sphere", {0.5, 0.0, 0.03}}};
  for (const auto& [shape, p_WT] : cases) {
    const TrialResult mean = GripperLabeller(LabellerConfig{}, Primitive(shape), ObjectPlacement{}).Label(Command(p_WT, 0.3));
    const TrialResult every = GripperLabeller(every_step, Primitive(shape), ObjectPlacement{}).Label(Command(p_WT, 0.3));
    EXPECT_TRUE(mean.grasp.success) << shape << ": " << mean.grasp.detail;
    EXPECT_TRUE(every.grasp.success) << shape << ": " << every.grasp.detail;
    EXPECT_LE(mean.grasp.steps, every.grasp.steps) << shape;
    // The box, gripped 17 degrees off its faces, turns in the pads: 1.2 mm apart at the end.
    EXPECT_NEAR(mean.grasp.final_opening_m, every.grasp.final_opening_m, 2e-3) << shape;
  }
}

// The labeller's solver judges the pads' spinning rows as contact speeds
// (WorldConfig::angular_residual_lever_m), so it stops earlier on a light object. The 5 cm cube
// at 10 g squeezed at 80 N per pad (8,000 m/s^2), and at 5 g at 40 N, must still be lifted and
// held with the cube turned 0, 90 and 180 degrees (the physics-check's light-object rows,
// docs/physics.md setting 13, with the labeller's sequence).
TEST(GripperLabellerTest, ALightObjectSqueezedHardIsHeld) {
  ASSERT_GT(LabellerConfig{}.world.angular_residual_lever_m, 0.0);
  ObjectSpec box = Primitive("box");
  for (const auto& [mass, force] : {std::pair{0.01, 80.0}, std::pair{0.005, 40.0}}) {
    box.primitive->mass_kg = mass;
    LabellerConfig config;
    config.robot.gripper.force_limit_n = force;
    for (const double yaw : {0.0, M_PI / 2, M_PI}) {
      ObjectPlacement placement;
      placement.yaw = yaw;
      const GripperLabeller labeller(config, box, placement);
      ASSERT_FALSE(labeller.problem());
      const TrialResult result = labeller.Label(Command({placement.x, placement.y, 0.025}, 0.0));
      EXPECT_TRUE(result.grasp.success) << mass << " kg, " << force << " N, yaw " << yaw << ": " << result.grasp.detail;
    }
  }
}

TEST(GripperLabellerTest, TheLabellerAndTheUr5TrialAgreeOnPrimitives) {
  // A few known cases both ways: centred grasps hold, a grasp across a long box's long side does
  // not fit the stroke, a finger on the object collides.
  struct Case {
    std::string shape;
    Eigen::Vector3d p_WT;
    double yaw;
  };
  const std::vector<Case> cases{{"box", {0.5, 0.0, 0.025}, 0.0},
                                {"sphere", {0.5, 0.0, 0.03}, 0.7},
                                {"cylinder", {0.5, 0.0, 0.07}, -0.4},
                                {"box", {0.5 - 0.042, 0.0, 0.025}, 0.0},
                                {"box", {0.5, 0.15, 0.025}, 0.0}};
  for (const Case& c : cases) {
    const GripperLabeller labeller(LabellerConfig{}, Primitive(c.shape), ObjectPlacement{});
    const TrialResult labelled = labeller.Label(Command(c.p_WT, c.yaw));
    const TrialResult trial = RunPrimitiveTrial(TrialConfig{}, DefaultPrimitive(c.shape), ObjectPlacement{},
                                                Command(c.p_WT, c.yaw));
    EXPECT_EQ(labelled.grasp.success, trial.grasp.success)
        << c.shape << ": labeller " << labelled.grasp.detail << "; trial " << trial.grasp.detail;
    EXPECT_EQ(labelled.grasp.reason, trial.grasp.reason) << c.shape;
  }
}

TEST(GripperLabellerTest, ASuccessLiftsTheObjectTheGraspWasAimedAt) {
  // Two cubes 12 cm apart; the grasp closes on the second one.
  ObjectPlacement first, second;
  second.y = 0.12;
  const GripperLabeller labeller(LabellerConfig{}, {{Primitive("box"), first, 0.0}, {Primitive("box"), second, 0.0}});
  ASSERT_EQ(labeller.object_count(), 2);
  const GraspCommand on_second = Command({0.5, 0.12, 0.025}, 0.0);
  const TrialResult aimed = labeller.Label(on_second, 1);
  EXPECT_TRUE(aimed.grasp.success) << aimed.grasp.detail;
  const TrialResult other = labeller.Label(on_second, 0);  // the first cube stays on the table
  EXPECT_FALSE(other.grasp.success) << other.grasp.detail;
  EXPECT_THROW(labeller.Label(on_second, 2), std::invalid_argument);
}

TEST(GripperLabellerTest, APileSettlesWithTheLaterObjectsOnTheEarlierOnes) {
  // A cube dropped 5 cm above where another stands comes to rest on top of it.
  const GripperLabeller labeller(LabellerConfig{}, {{Primitive("box"), ObjectPlacement{}, 0.0},
                                                    {Primitive("box"), ObjectPlacement{}, 0.05}});
  ASSERT_FALSE(labeller.problem());
  const TrialResult top = labeller.Label(Command({0.5, 0.0, 0.075}, 0.0), 1);
  const TrialResult bottom = labeller.Label(Command({0.5, 0.0, 0.075}, 0.0), 0);
  EXPECT_NEAR(top.p_WO_rest.z() - bottom.p_WO_rest.z(), 0.05, 0.003);  // one 5 cm cube higher
  EXPECT_NEAR(top.p_WO_rest.x(), 0.5, 0.01);
  EXPECT_TRUE(top.grasp.success) << top.grasp.detail;
  EXPECT_FALSE(bottom.grasp.success) << bottom.grasp.detail;  // the lower cube stays
}

}  // namespace
}  // namespace nasgrasp
