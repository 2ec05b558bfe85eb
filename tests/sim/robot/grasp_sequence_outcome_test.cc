// The grasp sequence's verdicts, judged on a scripted hand and object: the TCP goes exactly
// where it is sent, the pads stop at the object's width, and the object rises and touches the
// fingers as each case says. Physics cannot stage these cases exactly (an object that rises a
// third of the way, pads stopped by something that is not the object, contact lost while the
// object stays up), and each verdict decides a trial's outcome.

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/robot/grasp_executor.h"

namespace nasgrasp {
namespace {

class ScriptedHand : public GraspEffector {
 public:
  ScriptedHand(double object_width_m, double dt) : width_(object_width_m), dt_(dt) {
    X_.setIdentity();
    X_.translation() = Eigen::Vector3d(0.5, 0.0, 0.45);
  }
  const GripperConfig& gripper() const override { return config_; }
  void CommandGripper(double speed_mps, double) override {
    const double before = opening_;
    opening_ = std::clamp(opening_ + 2.0 * speed_mps * dt_, width_, config_.stroke_m);
    rate_ = (opening_ - before) / dt_;
  }
  double Opening() const override { return opening_; }
  double OpeningRate() const override { return rate_; }
  double GripperForce() const override { return 5.0; }
  const std::vector<BodyId>& fingers() const override { return fingers_; }
  const std::vector<BodyId>& non_fingers() const override { return others_; }
  Eigen::Isometry3d X_WT() const override { return X_; }
  std::optional<std::string> Plan(const GraspPoses&) override { return std::nullopt; }
  void MoveToPreGrasp(const GraspPoses& poses, const std::function<void()>& step) override {
    X_ = poses.pre;
    for (int k = 0; k < 10; ++k) step();
  }
  std::optional<std::string> CommandTcp(const Eigen::Isometry3d& X_WT_ref, double) override {
    X_ = X_WT_ref;
    return std::nullopt;
  }
  void HoldTcp() override {}

 private:
  GripperConfig config_;
  double width_, dt_;
  double opening_ = GripperConfig{}.stroke_m, rate_ = 0.0;
  Eigen::Isometry3d X_;
  std::vector<BodyId> fingers_{BodyId{101}, BodyId{102}}, others_;
};

// How the scripted object answers: the fraction of the TCP's rise it follows, and whether the
// pads touch it (at its width, before the top of the lift, or never).
struct Script {
  double follows = 1.0;
  enum class Touch { kAtWidth, kUntilTheTop, kNever } touch = Touch::kAtWidth;
};

GraspResult RunScript(const Script& script) {
  World world;
  ScriptedHand hand(0.04, world.time_step_s());
  GraspCommand command;
  command.p_WT = Eigen::Vector3d(0.5, 0.0, 0.02);
  command.width_m = 0.04;
  const GraspSequenceConfig config;
  const double top = command.p_WT.z() + config.lift_height_m;
  GraspTarget target;
  target.p_WO = [&]() -> Eigen::Vector3d {
    const double rise = std::max(0.0, hand.X_WT().translation().z() - command.p_WT.z());
    const bool holding = hand.Opening() <= 0.04 + 1e-9 && script.touch != Script::Touch::kNever;
    return Eigen::Vector3d(0.5, 0.0, 0.02 + (holding ? script.follows * rise : 0.0));
  };
  target.soft_touches = [&](BodyId) {
    if (script.touch == Script::Touch::kNever || hand.Opening() > 0.04 + 1e-9) return false;
    return script.touch == Script::Touch::kAtWidth || hand.X_WT().translation().z() < top - 1e-6;
  };
  return ExecuteGraspWith(&world, &hand, target, command, config);
}

TEST(GraspSequenceOutcomeTest, AnObjectThatFollowsTheLiftAndStaysHeldSucceeds) {
  const GraspResult r = RunScript(Script{});
  EXPECT_TRUE(r.success) << r.detail;
  EXPECT_EQ(r.reason, FailureReason::kNone);
  EXPECT_NEAR(r.lift_height_m, GraspSequenceConfig{}.lift_height_m, 1e-9);
}

TEST(GraspSequenceOutcomeTest, AnObjectThatRoseAThirdOfTheWaySlipped) {
  Script script;
  script.follows = 0.3;  // 6 cm of the 20 cm lift: below the 50 % that counts as lifted
  const GraspResult r = RunScript(script);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::kSlipped) << r.detail;
  EXPECT_NE(r.detail.find("rose only 0.060 m"), std::string::npos) << r.detail;
}

TEST(GraspSequenceOutcomeTest, PadsStoppedByNothingButTheObjectMissed) {
  Script script;
  script.touch = Script::Touch::kNever;  // the pads stop at 4 cm, but neither touches the object
  const GraspResult r = RunScript(script);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::kMissed) << r.detail;
  EXPECT_NEAR(r.final_opening_m, 0.04, 1e-9);
}

TEST(GraspSequenceOutcomeTest, AnObjectNoLongerBetweenTheFingersAfterTheHoldWasDropped) {
  Script script;
  script.touch = Script::Touch::kUntilTheTop;  // up with the hand, then out of the pads
  const GraspResult r = RunScript(script);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::kDropped) << r.detail;
  EXPECT_NE(r.detail.find("no longer between the fingers"), std::string::npos) << r.detail;
}

}  // namespace
}  // namespace nasgrasp
