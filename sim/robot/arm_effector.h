#pragma once
// The UR5 as the grasp sequence's effector: TCP poses through the closed-form IK (elbow up when
// asked), followed by the arm's joint motors; free moves as joint-space moves.

#include "sim/robot/grasp_executor.h"
#include "sim/robot/robot.h"

namespace nasgrasp {

class ArmEffector : public GraspEffector {
 public:
  ArmEffector(Robot* robot, const GraspSequenceConfig& config);

  const GripperConfig& gripper() const override { return robot_->config().gripper; }
  void CommandGripper(double speed_mps, double force_limit_n) override {
    robot_->CommandGripper(speed_mps, force_limit_n);
  }
  double Opening() const override { return robot_->Opening(); }
  double OpeningRate() const override { return robot_->OpeningRate(); }
  double GripperForce() const override { return robot_->GripperForce(); }
  const std::vector<BodyId>& fingers() const override { return robot_->fingers(); }
  const std::vector<BodyId>& non_fingers() const override { return robot_->non_fingers(); }
  Eigen::Isometry3d X_WT() const override { return robot_->X_WT(); }
  /// IK for every pose and along the descent and the lift (no joint jumps).
  std::optional<std::string> Plan(const GraspPoses& poses) override;
  /// Joint-space moves to above the grasp point, then to the grasp's yaw.
  void MoveToPreGrasp(const GraspPoses& poses, const std::function<void()>& step) override;
  std::optional<std::string> CommandTcp(const Eigen::Isometry3d& X_WT_ref, double dt) override;
  void HoldTcp() override;

 private:
  /// The IK solution nearest q_near, or why there is none.
  std::optional<JointVector> SolveNear(const Eigen::Isometry3d& X_WT, const JointVector& q_near,
                                       const std::string& what, std::string* problem) const;
  std::optional<std::string> CheckLine(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                       JointVector q, const std::string& what) const;
  void FollowJointMove(const JointVector& q_goal, const std::function<void()>& step);

  Robot* robot_;
  const GraspSequenceConfig& config_;
  std::function<bool(const JointVector&)> accept_;  ///< IK branch filter (elbow up)
  JointVector q_ref_ = JointVector::Zero();
  JointVector q_above_ = JointVector::Zero(), q_pre_ = JointVector::Zero();
};

}  // namespace nasgrasp
