#pragma once
// The paper's grasp sequence for a top-down grasp: move 25 cm above the grasp point with the
// gripper fully open, turn to the grasp yaw, descend in a straight line, close at the force
// limit until the fingers stall, lift, hold. Every motion goes through the arm's joint motors.

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot/grasp_outcome.h"
#include "sim/robot/robot.h"
#include "sim/physics/world.h"

namespace nasgrasp {

/// A top-down grasp in W: the TCP (midway between the pads) at p_WT, the pads' closing direction
/// at `yaw` [rad] from X of W, and the opening the detector asked for [m].
struct GraspCommand {
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double width_m = GripperConfig{}.stroke_m;  ///< default: fully open
};

/// Every constant of the sequence [SI units].
struct GraspSequenceConfig {
  /// TCP before the trial (pointing down, yaw 0): out of the default camera's view.
  Eigen::Vector3d home_p_WT{0.25, 0.0, 0.45};
  double approach_height_m = 0.25;   ///< pre-grasp height above the grasp point
  double joint_speed_fraction = 0.6; ///< of the joint velocity limits for free moves
  double approach_speed_mps = 0.5;   ///< peak TCP speed of the descent
  double lift_height_m = 0.20;
  double lift_speed_mps = 0.4;
  double hold_time_s = 1.0;
  double settle_time_s = 0.1;        ///< pause after arriving at the grasp pose
  double close_timeout_s = 1.5;
  bool preshape_to_width = false;    ///< open only to width + preshape_margin_m (paper: fully)
  double preshape_margin_m = 0.02;
  double collision_force_n = 15.0;   ///< contact force before closing that counts as a collision
  double tracking_error_m = 0.02;    ///< TCP further than this from its reference: blocked
  double success_lift_fraction = 0.5;  ///< the object must rise this fraction of lift_height_m
  double missed_opening_m = 0.002;   ///< an opening below this after closing holds nothing
  double shake_amplitude_m = 0.0;    ///< optional shake during the hold (0 = none)
  double shake_frequency_hz = 2.0;
  double path_check_step_m = 0.01;   ///< spacing of IK checks along straight lines
  /// A soft target that can be parked (GraspTarget::park) leaves the simulation once it rests
  /// during the approach, until the TCP comes this close to its bounds: the fingers reach at
  /// most half the stroke (0.0425 m) and the pad depth (0.02 m) from the TCP. 0: never parked.
  double soft_wake_distance_m = 0.10;
  /// No node faster than this: the soft target rests. A sponge on the table never goes below
  /// about 1 mm/s (contact jitter of 1-3 mm/s), so it parks at one instant of that jitter.
  double soft_rest_speed_mps = 0.002;
  /// Plan with the elbow above the shoulder-wrist line only: near full extension the elbow-down
  /// branch is close in joint space, and a flip would sweep the forearm through the table.
  bool elbow_up_only = true;
};

/// The opening [m] the fingers have while the TCP descends to a grasp of `width_m`: the stroke,
/// or width + margin when the sequence preshapes.
double DescentOpening(const GraspSequenceConfig& config, double stroke_m, double width_m);

/// The grip as the executor measures it, handed to a target's damage check.
struct GripState {
  double grip_force_n = 0.0;        ///< mean pad force now [N]
  double opening_m = 0.0;           ///< distance between the pads now
  double contact_opening_m = -1.0;  ///< the opening when both pads first touched (-1: not yet)
};

/// What the grasp is aimed at: its bodies and a reference point (e.g. its centre of mass).
struct GraspTarget {
  std::vector<BodyId> bodies;
  std::function<Eigen::Vector3d()> p_WO;
  /// Soft bodies only: whether the body touches a collider. Their contacts are not in Bullet's
  /// manifolds, so the pad force is then the gripper actuator's force.
  std::function<bool(BodyId)> soft_touches;
  /// Soft bodies, optional: takes the body out of the simulation if no node is faster than the
  /// speed given, returning whether it did (see GraspSequenceConfig::soft_wake_distance_m);
  /// puts it back; and its bounds.
  std::function<bool(double rest_speed_mps)> park;
  std::function<void()> unpark;
  std::function<void(Eigen::Vector3d* lo, Eigen::Vector3d* hi)> bounds;
  /// Optional: a damage check run every step after closing; returns a reason when damaged.
  std::function<std::optional<std::string>(const GripState&)> damage_check;
};

struct GraspResult {
  bool success = false;
  FailureReason reason = FailureReason::kNone;
  std::string detail;               ///< a sentence for people: what happened
  double lift_height_m = 0.0;       ///< object rise at the end, relative to its rest height
  double max_grip_force_n = 0.0;    ///< peak of the mean pad contact normal force
  double sim_time_s = 0.0;          ///< simulated time of the whole sequence
  double final_opening_m = 0.0;
  double contact_opening_m = -1.0;  ///< opening when both pads first touched (-1: never)
  int steps = 0;
};

/// Called after every physics step with the phase name ("approach", "close", "carry").
using StepObserver = std::function<void(const char* phase)>;

/// The TCP poses of a top-down grasp: above the grasp point at yaw 0, above it turned to the
/// grasp's yaw, at the grasp point, and lifted.
struct GraspPoses {
  Eigen::Isometry3d above, pre, grasp, lift;
};

/// What the grasp sequence drives: a TCP that follows poses, with a parallel gripper on it. The
/// UR5 through IK and its joint motors (ArmEffector, sim/robot/arm_effector.h) and the dataset
/// labeller's floating gripper (sim/robot/floating_gripper.h) are two; the sequence, its contact
/// checks and its outcomes are the same for both.
class GraspEffector {
 public:
  virtual ~GraspEffector() = default;
  virtual const GripperConfig& gripper() const = 0;
  /// Positive speed opens [m/s per finger]; each pad pushes with at most force_limit_n.
  virtual void CommandGripper(double speed_mps, double force_limit_n) = 0;
  virtual double Opening() const = 0;       ///< distance between the pads [m]
  virtual double OpeningRate() const = 0;   ///< [m/s]
  virtual double GripperForce() const = 0;  ///< per pad during the last step [N]
  virtual const std::vector<BodyId>& fingers() const = 0;
  virtual const std::vector<BodyId>& non_fingers() const = 0;  ///< every other collider
  virtual Eigen::Isometry3d X_WT() const = 0;  ///< the TCP from the simulation state
  /// Checks every move of the grasp before anything moves: why one is impossible, if it is.
  virtual std::optional<std::string> Plan(const GraspPoses& poses) = 0;
  /// Brings the TCP from wherever it is to poses.pre, calling step() after each command.
  virtual void MoveToPreGrasp(const GraspPoses& poses, const std::function<void()>& step) = 0;
  /// The TCP reference for the next step, reached in dt [s]; why it cannot be followed, if not.
  virtual std::optional<std::string> CommandTcp(const Eigen::Isometry3d& X_WT_ref, double dt) = 0;
  /// Keeps the TCP at the last reference for the next step.
  virtual void HoldTcp() = 0;
};

/// Runs the sequence in `world` with `effector`, starting wherever it is. Never throws on a
/// physical failure: those are results. @throws std::invalid_argument for a non-finite command.
GraspResult ExecuteGraspWith(World* world, GraspEffector* effector, const GraspTarget& target,
                             const GraspCommand& command, const GraspSequenceConfig& config,
                             const StepObserver& observer = {});

/// ExecuteGraspWith the UR5: IK and its joint motors (see ArmEffector).
GraspResult ExecuteGrasp(World* world, Robot* robot, const GraspTarget& target,
                         const GraspCommand& command, const GraspSequenceConfig& config,
                         const StepObserver& observer = {});

/// The arm configuration with the TCP at config.home_p_WT pointing down.
/// @throws std::runtime_error when the home pose is unreachable.
JointVector HomeConfiguration(const GraspSequenceConfig& config, const Ur5Kinematics& kinematics,
                              const Eigen::Isometry3d& X_FT);

/// Puts the robot's arm at HomeConfiguration (a set-up step: it teleports) and returns it.
JointVector MoveToHome(Robot* robot, const GraspSequenceConfig& config);

}  // namespace nasgrasp
