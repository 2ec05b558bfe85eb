#include "sim/robot/arm_effector.h"

#include <cmath>
#include <stdexcept>

#include "common/text_format.h"
#include "sim/robot/trajectory.h"

namespace nasgrasp {

ArmEffector::ArmEffector(Robot* robot, const GraspSequenceConfig& config)
    : robot_(robot), config_(config), q_ref_(robot->ArmPositions()) {
  if (config.elbow_up_only) {
    const Ur5Kinematics* kinematics = &robot->kinematics();
    accept_ = [kinematics](const JointVector& q) { return kinematics->IsElbowUp(q); };
  }
}

std::optional<JointVector> ArmEffector::SolveNear(const Eigen::Isometry3d& X_WT, const JointVector& q_near,
                                                  const std::string& what, std::string* problem) const {
  const Eigen::Isometry3d X_WF = X_WT * robot_->X_FT().inverse();
  const auto q = robot_->kinematics().InverseClosest(X_WF, q_near, robot_->limits(), accept_);
  if (!q) {
    const Eigen::Vector3d p = X_WT.translation();
    *problem = what + " (" + FormatFixed(p.x()) + ", " + FormatFixed(p.y()) + ", " + FormatFixed(p.z()) +
               ") m has no IK solution within joint limits";
  }
  return q;
}

// Follows a straight TCP line by IK at path_check_step_m and checks it never needs a jump.
std::optional<std::string> ArmEffector::CheckLine(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                                  JointVector q, const std::string& what) const {
  const double length = (to.translation() - from.translation()).norm();
  const int samples = std::max(2, static_cast<int>(std::ceil(length / config_.path_check_step_m)));
  const CartesianLine line(from, to, 1.0, 0.0);
  std::string problem;
  for (int k = 0; k <= samples; ++k) {
    const auto next = SolveNear(line.X_WT(line.duration_s() * k / samples), q, what, &problem);
    if (!next) return problem;
    if ((*next - q).cwiseAbs().maxCoeff() > 0.5) return what + " passes a singularity (joint jump)";
    q = *next;
  }
  return std::nullopt;
}

std::optional<std::string> ArmEffector::Plan(const GraspPoses& poses) {
  q_ref_ = robot_->ArmPositions();
  std::string problem;
  const auto q_above = SolveNear(poses.above, q_ref_, "pre-grasp point", &problem);
  if (!q_above) return problem;
  const auto q_pre = SolveNear(poses.pre, *q_above, "pre-grasp pose", &problem);
  if (!q_pre) return problem;
  const auto q_grasp = SolveNear(poses.grasp, *q_pre, "grasp pose", &problem);
  if (!q_grasp) return problem;
  if (auto bad = CheckLine(poses.pre, poses.grasp, *q_pre, "descent")) return bad;
  if (auto bad = CheckLine(poses.grasp, poses.lift, *q_grasp, "lift")) return bad;
  q_above_ = *q_above;
  q_pre_ = *q_pre;
  return std::nullopt;
}

void ArmEffector::FollowJointMove(const JointVector& q_goal, const std::function<void()>& step) {
  const JointMove move(q_ref_, q_goal, robot_->velocity_limits(), config_.joint_speed_fraction, 0.2);
  const double dt = robot_->world()->time_step_s();
  const int n = static_cast<int>(std::ceil(move.duration_s() / dt));
  for (int k = 1; k <= n; ++k) {
    robot_->CommandArm(move.q(k * dt), move.qd(k * dt));
    step();
  }
  q_ref_ = q_goal;
}

void ArmEffector::MoveToPreGrasp(const GraspPoses&, const std::function<void()>& step) {
  FollowJointMove(q_above_, step);
  FollowJointMove(q_pre_, step);
}

std::optional<std::string> ArmEffector::CommandTcp(const Eigen::Isometry3d& X_WT_ref, double dt) {
  std::string problem;
  const auto q = SolveNear(X_WT_ref, q_ref_, "straight-line point", &problem);
  if (!q) return problem;
  robot_->CommandArm(*q, (*q - q_ref_) / dt);
  q_ref_ = *q;
  return std::nullopt;
}

void ArmEffector::HoldTcp() { robot_->CommandArm(q_ref_, JointVector::Zero()); }

GraspResult ExecuteGrasp(World* world, Robot* robot, const GraspTarget& target, const GraspCommand& command,
                         const GraspSequenceConfig& config, const StepObserver& observer) {
  ArmEffector arm(robot, config);
  return ExecuteGraspWith(world, &arm, target, command, config, observer);
}

JointVector HomeConfiguration(const GraspSequenceConfig& config, const Ur5Kinematics& kinematics,
                              const Eigen::Isometry3d& X_FT) {
  // Elbow up: of all solutions, the one with the highest elbow keeps the arm clear of the table
  // and the objects; among equally high ones, the one closest to a zero base rotation.
  const Eigen::Isometry3d X_WF = TopDownPose(config.home_p_WT, 0.0) * X_FT.inverse();
  const auto solutions = kinematics.InverseAll(X_WF);
  if (solutions.empty()) throw std::runtime_error("the home TCP position is unreachable");
  const JointVector* best = nullptr;
  double best_height = -1e9;
  for (const auto& q : solutions) {
    const double height = kinematics.FramePose(q, 2).translation().z();
    const bool higher = height > best_height + 1e-3;
    const bool as_high = std::abs(height - best_height) <= 1e-3;
    if (higher || (as_high && q.norm() < best->norm())) {
      best = &q;
      best_height = std::max(best_height, height);
    }
  }
  return *best;
}

JointVector MoveToHome(Robot* robot, const GraspSequenceConfig& config) {
  const JointVector q_home = HomeConfiguration(config, robot->kinematics(), robot->X_FT());
  robot->ResetArm(q_home);
  return q_home;
}

}  // namespace nasgrasp
