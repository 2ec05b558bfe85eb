#pragma once
// The trials' parallel gripper without the arm, for labelling grasps fast: the same gripper URDF,
// pads, friction, actuator and force limit as sim/robot/robot.h, carried by a motorised gantry (three
// prismatic joints along X, Y, Z of W and a revolute one about Z) whose joint values are the
// TCP's position and yaw. It starts where it is put, already turned and open: no IK and no
// approach from 25 cm.

#include <Eigen/Geometry>
#include <memory>

#include "sim/robot/grasp_executor.h"
#include "sim/robot/parallel_gripper.h"
#include "sim/robot/robot.h"

namespace nasgrasp {

/// The gantry's drives: Bullet's velocity-level PD motors, as the arm's joints.
struct GantryConfig {
  double max_force_n = 500.0;   ///< per prismatic joint [N]
  double max_torque_nm = 50.0;  ///< yaw joint [N m]
  ArmControlConfig control;     ///< the arm's gains
};

/// The gripper + gantry description: gantry_base (fixed), gantry_{x,y,z,yaw}, then the gripper
/// URDF with its TCP at the yaw carriage's origin, pointing down. Parsed once per process and path.
std::shared_ptr<const RobotDescription> LoadFloatingGripper(const RobotConfig& config);

class FloatingGripper : public GraspEffector {
 public:
  /// Adds the gripper to `world`, fully open, with the TCP at X_WT (top-down, see TopDownPose).
  FloatingGripper(World* world, const RobotConfig& config, const GantryConfig& gantry,
                  const Eigen::Isometry3d& X_WT);

  const GripperConfig& gripper() const override { return config_.gripper; }
  void CommandGripper(double speed_mps, double force_limit_n) override {
    gripper_->Command(speed_mps, force_limit_n);
  }
  double Opening() const override { return gripper_->Opening(); }
  double OpeningRate() const override { return gripper_->OpeningRate(); }
  double GripperForce() const override { return gripper_->Force(); }
  const std::vector<BodyId>& fingers() const override { return gripper_->fingers(); }
  const std::vector<BodyId>& non_fingers() const override { return gripper_->non_fingers(); }
  Eigen::Isometry3d X_WT() const override;
  /// Every top-down pose within the gantry's travel is reachable.
  std::optional<std::string> Plan(const GraspPoses& poses) override;
  /// Puts the open gripper at poses.pre at rest (it teleports).
  void MoveToPreGrasp(const GraspPoses& poses, const std::function<void()>& step) override;
  std::optional<std::string> CommandTcp(const Eigen::Isometry3d& X_WT_ref, double dt) override;
  void HoldTcp() override;

  /// Puts the TCP at X_WT at rest, fingers fully open (a set-up step: it teleports).
  void Reset(const Eigen::Isometry3d& X_WT);
  const MultiBodyHandle& handle() const { return *handle_; }

 private:
  /// (x, y, z, yaw) of a top-down TCP pose.
  static Eigen::Vector4d GantryValues(const Eigen::Isometry3d& X_WT);
  void Drive(const Eigen::Vector4d& q, const Eigen::Vector4d& qd);

  World* world_;
  RobotConfig config_;
  GantryConfig gantry_;
  MultiBodyHandle* handle_ = nullptr;
  int links_[4] = {};
  MotorId motors_[4];
  MultiBodyHandle::LinkFrame tcp_frame_;
  std::unique_ptr<ParallelGripper> gripper_;
  Eigen::Vector4d q_ref_ = Eigen::Vector4d::Zero();
};

}  // namespace nasgrasp
