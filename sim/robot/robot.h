#pragma once
// The UR5 with the parallel gripper on its flange, as simulated: joint motors for the arm (within
// the UR5's torque and velocity limits), one actuator for the gripper, and the kinematic model.
// Frames: W world, B robot base (= W here), F flange (tool0), T tool centre point between the pads.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot/parallel_gripper.h"
#include "sim/physics/robot_description.h"
#include "sim/robot/ur5_kinematics.h"
#include "sim/physics/world.h"


namespace nasgrasp {

/// Gains of the arm's joint motors (Bullet's velocity-level PD motor).
struct ArmControlConfig {
  double position_gain = 0.3;  ///< fraction of the position error corrected per step, (0, 1]
  double velocity_gain = 1.0;  ///< weight of the velocity error, (0, 1]
};

struct GripperConfig {
  /// The widest opening between the pads [m] (a Robotiq 2F-85's 85 mm); the URDF's finger limits
  /// must give the same (checked when the robot is built).
  double stroke_m = 0.085;
  double force_limit_n = 40.0;       ///< grip force per pad [N], (0, 250]
  double close_speed_mps = 0.08;     ///< finger speed while closing [m/s] (a 2F-85: <= 0.15)
  double open_speed_mps = 0.1;       ///< finger speed while opening [m/s], (0, 0.15]
  double pad_friction = 1.0;         ///< Coulomb friction of the finger pads
  double pad_spinning_friction = 0.01;  ///< keeps round objects from twisting out [m]
  double stall_speed_mps = 0.002;    ///< a finger slower than this has stalled [m/s]
  int stall_steps = 12;              ///< the steps a stall is judged over (each, or their mean)
  /// Stalled when the mean speed over the last stall_steps steps is below stall_speed_mps
  /// (their displacement), instead of every one of those steps' speed.
  bool stall_on_mean_speed = false;
  /// Finger and palm geometry as the grasp planner sees it (robots/gripper/parallel_gripper.urdf):
  /// each pad's thickness along the closing line and width across it, how far the fingertips
  /// reach below the TCP and the palm stands above it, and the palm's size (across, along the
  /// closing line).
  double pad_thickness_m = 0.012;
  double pad_width_m = 0.022;
  double tip_below_tcp_m = 0.015;
  double palm_above_tcp_m = 0.040;
  Eigen::Vector2d palm_size_m{0.06, 0.13};
};

struct RobotConfig {
  std::string ur5_urdf;     ///< empty = robots/ur5/ur5.urdf of the source tree
  std::string gripper_urdf; ///< empty = robots/gripper/parallel_gripper.urdf
  std::string tcp_link = "tcp";
  std::string left_finger_joint = "left_finger_joint";
  std::string right_finger_joint = "right_finger_joint";
  double link_friction = 0.5;
  ArmControlConfig arm;
  GripperConfig gripper;
};

/// The UR5 + gripper description: both URDFs parsed (once per process and path) and the gripper
/// attached to tool0. @throws std::runtime_error from the parser.
std::shared_ptr<const RobotDescription> LoadUr5WithGripper(const RobotConfig& config);

/// Names of the UR5's six arm joints, base to wrist.
const std::vector<std::string>& Ur5JointNames();

class Robot {
 public:
  /// Adds the robot to `world` with its base at the origin of W and the arm at q_initial.
  Robot(World* world, const RobotConfig& config, const JointVector& q_initial);
  ~Robot();

  /// Puts the arm at q at rest and holds it there. For setting up a trial only: it teleports.
  void ResetArm(const JointVector& q);

  JointVector ArmPositions() const;
  JointVector ArmVelocities() const;
  /// Sets the arm motors' targets for the next step: positions [rad] and velocities [rad/s].
  void CommandArm(const JointVector& q_ref, const JointVector& qd_ref);
  /// Drives the gripper actuator: positive speed opens [m/s per finger]. The actuator force is
  /// limited so each pad pushes with at most `force_limit_n`.
  void CommandGripper(double speed_mps, double force_limit_n) { gripper_->Command(speed_mps, force_limit_n); }
  /// Distance between the pads [m], 0 .. GripperConfig::stroke_m.
  double Opening() const { return gripper_->Opening(); }
  /// Rate of change of the opening [m/s].
  double OpeningRate() const { return gripper_->OpeningRate(); }
  /// The force each pad pushes with during the last step [N] (ParallelGripper::Force).
  double GripperForce() const { return gripper_->Force(); }
  /// Left minus right finger position [m]: 0 when the fingers move symmetrically.
  double FingerAsymmetry() const { return gripper_->FingerAsymmetry(); }

  Eigen::Isometry3d X_WF() const;  ///< flange pose from the simulation state
  Eigen::Isometry3d X_WT() const;  ///< TCP pose from the simulation state
  const Eigen::Isometry3d& X_FT() const { return X_FT_; }

  const Ur5Kinematics& kinematics() const { return kinematics_; }
  const JointLimits& limits() const { return limits_; }
  const JointVector& velocity_limits() const { return velocity_limits_; }
  const JointVector& effort_limits() const { return effort_limits_; }
  const RobotConfig& config() const { return config_; }
  World* world() const { return world_; }

  const std::vector<BodyId>& fingers() const { return gripper_->fingers(); }
  /// Every collider that is not a finger: arm links and the gripper body.
  const std::vector<BodyId>& non_fingers() const { return gripper_->non_fingers(); }
  const MultiBodyHandle& handle() const { return *handle_; }

 private:
  /// The arm's six joint motors holding q_initial.
  void AddArmMotors(const JointVector& q_initial);

  World* world_;
  RobotConfig config_;
  MultiBodyHandle* handle_ = nullptr;
  Ur5Kinematics kinematics_;
  JointLimits limits_;
  JointVector velocity_limits_;
  JointVector effort_limits_;
  int arm_links_[6] = {};
  MultiBodyHandle::LinkFrame flange_frame_;
  MultiBodyHandle::LinkFrame tcp_frame_;
  Eigen::Isometry3d X_FT_ = Eigen::Isometry3d::Identity();
  MotorId arm_motors_[6];  ///< owned by the world
  std::unique_ptr<ParallelGripper> gripper_;
};

}  // namespace nasgrasp
