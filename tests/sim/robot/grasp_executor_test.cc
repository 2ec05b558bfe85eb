#include "sim/robot/grasp_executor.h"

#include <gtest/gtest.h>

#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

TrialResult Trial(const std::string& object, const Eigen::Vector3d& p_WT, double yaw,
                  double force_n = 40.0) {
  TrialConfig config;
  config.robot.gripper.force_limit_n = force_n;
  ObjectPlacement placement;
  GraspCommand command;
  command.p_WT = p_WT;
  command.yaw = yaw;
  command.width_m = 0.08;
  return RunPrimitiveTrial(config, DefaultPrimitive(object), placement, command);
}

TEST(GraspExecutorTest, CentredGraspOnCubeSucceeds) {
  const TrialResult trial = Trial("box", {0.5, 0.0, 0.025}, 0.0);
  EXPECT_TRUE(trial.grasp.success) << trial.grasp.detail;
  EXPECT_EQ(trial.grasp.reason, FailureReason::kNone);
  EXPECT_NEAR(trial.grasp.lift_height_m, 0.20, 0.01);
  // The pads squeeze with the force limit (40 N per pad), measured from contact impulses.
  EXPECT_NEAR(trial.grasp.max_grip_force_n, 40.0, 8.0);
  EXPECT_NEAR(trial.grasp.final_opening_m, 0.05, 0.003);
  EXPECT_GT(trial.grasp.sim_time_s, 2.0);
}

// The trial's object settles until it rests (12 steps under 1 mm/s), then sleeps until the
// fingers come near; the grasp wakes it and holds it as before. With sleep_below_mps = 0 it
// settles the whole 0.2 s and stays awake.
TEST(GraspExecutorTest, ASettledObjectSleepsUntilTheGripperComesNear) {
  ObjectSpec box;
  box.name = "object";
  box.category = "primitive";
  box.primitive = DefaultPrimitive("box");
  GraspCommand command;
  command.p_WT = {0.5, 0.0, 0.025};
  command.width_m = 0.08;
  for (const double sleep_below : {1e-3, 0.0}) {
    TrialConfig config;
    config.sleep_below_mps = sleep_below;
    TrialScene scene = SetUpTrialScene(config, box, ObjectPlacement{});
    ASSERT_FALSE(scene.problem.has_value());
    const BodyId body = scene.placed.body_ids.front();
    EXPECT_EQ(scene.world->Asleep(body), sleep_below > 0.0);
    if (sleep_below > 0.0) {
      EXPECT_LT(scene.settle_steps, 48);
    } else {
      EXPECT_EQ(scene.settle_steps, 48);
    }
    const TrialResult trial = GraspInScene(config, &scene, command);
    EXPECT_TRUE(trial.grasp.success) << trial.grasp.detail;
    EXPECT_NEAR(trial.grasp.lift_height_m, 0.20, 0.01);
    EXPECT_FALSE(scene.world->Asleep(body));
  }
}

// A soft target leaves the simulation once it rests during the approach and comes back before
// the pads reach it: the TCP is then at least soft_wake_distance_m from its bounds.
TEST(GraspExecutorTest, ASoftTargetIsParkedUntilTheGripperComesNear) {
  ObjectSpec sponge;  // SoftObjectSpec's defaults: a 5 x 8 x 4 cm sponge of E = 30 kPa
  sponge.name = "sponge";
  sponge.soft = SoftObjectSpec{};
  GraspCommand command;
  command.p_WT = {0.5, 0.0, 0.02};
  command.width_m = 0.05;
  for (const double wake_m : {0.10, 0.0}) {
    TrialConfig config;
    config.robot.gripper.force_limit_n = 5.0;
    config.sequence.soft_wake_distance_m = wake_m;
    config.sequence.lift_height_m = 0.05;  // shorter than a trial's: the test is about the approach
    config.sequence.hold_time_s = 0.1;
    TrialScene scene = SetUpTrialScene(config, sponge, ObjectPlacement{});
    ASSERT_FALSE(scene.problem.has_value());
    const BodyId body = scene.placed.body_ids.front();
    Eigen::Vector3d lo, hi;
    scene.world->SoftBodyBounds(body, &lo, &hi);
    int parked_steps = 0;
    double nearest_parked_m = 1e9;
    const GraspResult grasp = ExecuteGrasp(
        scene.world.get(), scene.robot.get(), scene.placed.target, command, config.sequence,
        [&](const char*) {
          if (!scene.world->SoftBodyParked(body)) return;
          ++parked_steps;
          const Eigen::Vector3d p = scene.robot->X_WT().translation();
          nearest_parked_m = std::min(nearest_parked_m, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
        });
    EXPECT_TRUE(grasp.success) << grasp.detail;
    EXPECT_FALSE(scene.world->SoftBodyParked(body));
    if (wake_m > 0) {
      EXPECT_GT(parked_steps, 100);  // the move to the pre-grasp pose, and most of the descent
      EXPECT_GE(nearest_parked_m, wake_m - 0.01);  // at most one step (< 1 cm) closer
    } else {
      EXPECT_EQ(parked_steps, 0);
    }
  }
}

TEST(GraspExecutorTest, GraspBesideTheCubeMisses) {
  const TrialResult trial = Trial("box", {0.5, 0.12, 0.025}, 0.0);
  EXPECT_FALSE(trial.grasp.success);
  EXPECT_EQ(trial.grasp.reason, FailureReason::kMissed) << trial.grasp.detail;
  EXPECT_NEAR(trial.p_WO_final.x(), 0.5, 1e-3);  // the object was not disturbed
}

TEST(GraspExecutorTest, GraspOutOfReachIsUnreachableWithoutMoving) {
  const TrialResult trial = Trial("box", {1.6, 0.0, 0.025}, 0.0);
  EXPECT_EQ(trial.grasp.reason, FailureReason::kUnreachable) << trial.grasp.detail;
  EXPECT_EQ(trial.grasp.steps, 0);
}

TEST(GraspExecutorTest, GraspTooLowHitsTheTable) {
  const TrialResult trial = Trial("box", {0.5, 0.0, 0.0}, 0.0);
  EXPECT_EQ(trial.grasp.reason, FailureReason::kCollision) << trial.grasp.detail;
}

TEST(GraspExecutorTest, FingerLandingOnTheCubeIsACollision) {
  // The closing direction along X puts one finger right on top of a cube shifted by 4 cm.
  const TrialResult trial = Trial("box", {0.5 - 0.042, 0.0, 0.025}, 0.0);
  EXPECT_EQ(trial.grasp.reason, FailureReason::kCollision) << trial.grasp.detail;
}

TEST(GraspExecutorTest, CylinderAndSphereSucceed) {
  // 10 cm tall: grasp 3 cm below the top so the gripper body clears it.
  const TrialResult cylinder = Trial("cylinder", {0.5, 0.0, 0.07}, 0.3);
  EXPECT_TRUE(cylinder.grasp.success) << cylinder.grasp.detail;
  const TrialResult sphere = Trial("sphere", {0.5, 0.0, 0.03}, 1.2);
  EXPECT_TRUE(sphere.grasp.success) << sphere.grasp.detail;
}

TEST(GraspExecutorTest, YawBeyondHalfTurnIsTheSameGrasp) {
  const TrialResult a = Trial("box", {0.5, 0.0, 0.025}, 0.4);
  const TrialResult b = Trial("box", {0.5, 0.0, 0.025}, 0.4 + M_PI);
  EXPECT_EQ(a.grasp.steps, b.grasp.steps);
  EXPECT_DOUBLE_EQ(a.grasp.lift_height_m, b.grasp.lift_height_m);
}

TEST(GraspExecutorTest, SameTrialTwiceGivesIdenticalResults) {
  const TrialResult a = Trial("box", {0.5, 0.0, 0.025}, 0.2);
  const TrialResult b = Trial("box", {0.5, 0.0, 0.025}, 0.2);
  EXPECT_EQ(a.grasp.steps, b.grasp.steps);
  EXPECT_EQ(a.grasp.lift_height_m, b.grasp.lift_height_m);
  EXPECT_EQ(a.grasp.max_grip_force_n, b.grasp.max_grip_force_n);
  EXPECT_EQ(a.p_WO_final, b.p_WO_final);
}

TEST(GraspExecutorTest, NumericalBlowUpEndsAsUnstable) {
  TrialConfig config;
  World world(config.world);
  Robot robot(&world, config.robot, JointVector::Zero());
  MoveToHome(&robot, config.sequence);
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  GraspTarget target;
  target.bodies = {id};
  target.p_WO = [&world, id]() -> Eigen::Vector3d { return world.RigidBodyPose(id).translation(); };
  GraspCommand command;
  command.p_WT = Eigen::Vector3d(0.5, 0.0, 0.025);
  int steps = 0;
  // Corrupt the object's state mid-approach, as an exploding contact would.
  const GraspResult result =
      ExecuteGrasp(&world, &robot, target, command, config.sequence, [&](const char*) {
        if (++steps == 100) {
          Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
          X.translation() = Eigen::Vector3d::Constant(std::nan(""));
          world.SetRigidBodyPose(id, X);
        }
      });
  EXPECT_EQ(result.reason, FailureReason::kUnstable) << result.detail;
  EXPECT_NE(result.detail.find("object"), std::string::npos) << result.detail;
}

TEST(GraspExecutorTest, NonFiniteCommandIsRejected) {
  EXPECT_THROW(Trial("box", {std::nan(""), 0.0, 0.025}, 0.0), std::invalid_argument);
}

TEST(GraspOutcomeTest, NamesRoundTripAndUnknownListsValid) {
  for (auto reason : {FailureReason::kNone, FailureReason::kUnreachable, FailureReason::kCollision,
                      FailureReason::kMissed, FailureReason::kSlipped, FailureReason::kDropped,
                      FailureReason::kUnstable, FailureReason::kDamaged}) {
    EXPECT_EQ(ParseReason(ReasonName(reason)), reason);
  }
  try {
    ParseReason("exploded");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid: none, unreachable"), std::string::npos);
  }
}

}  // namespace
}  // namespace nasgrasp
