#include "sim/robot/grasp_executor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/text_format.h"
#include "sim/robot/trajectory.h"

namespace nasgrasp {

double DescentOpening(const GraspSequenceConfig& config, double stroke_m, double width_m) {
  return config.preshape_to_width ? std::min(stroke_m, width_m + config.preshape_margin_m) : stroke_m;
}

namespace {

// Ends the sequence early with a recorded failure.
struct Abort {
  FailureReason reason;
  std::string detail;
};

double WrapHalfTurn(double yaw) {
  // The gripper is symmetric: yaw and yaw + pi are the same grasp. Map into (-pi/2, pi/2].
  yaw = std::remainder(yaw, M_PI);
  return yaw <= -M_PI / 2 ? yaw + M_PI : yaw;
}

class Sequence {
 public:
  Sequence(World* world, GraspEffector* hand, const GraspTarget& target, const GraspCommand& command,
           const GraspSequenceConfig& config, const StepObserver& observer)
      : world_(world), hand_(hand), target_(target), command_(command), config_(config), observer_(observer) {}

  GraspResult Run() {
    GraspResult result;
    const double t0 = world_->time_s();
    z_rest_ = target_.p_WO().z();
    try {
      RunPhases();
      result.success = true;
      result.detail = "lifted " + FormatFixed(Rise()) + " m and held for " + FormatFixed(config_.hold_time_s, 2) +
                      " s";
    } catch (const Abort& abort) {
      result.success = false;
      result.reason = abort.reason;
      result.detail = abort.detail;
    }
    Wake();
    result.lift_height_m = unstable_ ? 0.0 : Rise();
    result.max_grip_force_n = max_grip_force_n_;
    result.sim_time_s = world_->time_s() - t0;
    result.final_opening_m = unstable_ ? 0.0 : hand_->Opening();
    result.contact_opening_m = grip_.contact_opening_m;
    result.steps = steps_;
    return result;
  }

 private:
  enum class Phase { kApproach, kClose, kCarry };

  double Rise() const { return target_.p_WO().z() - z_rest_; }

  // Ends the sequence when the effector cannot follow a reference.
  void Require(std::optional<std::string> problem) {
    if (problem) throw Abort{FailureReason::kUnreachable, *problem};
  }

  // A soft target at rest leaves the simulation while the TCP is far from it (until it wakes).
  void ParkOrWake() {
    const Eigen::Vector3d p = hand_->X_WT().translation();
    if (!parked_) {
      target_.bounds(&parked_lo_, &parked_hi_);
      if (Distance(p) < config_.soft_wake_distance_m) {
        may_park_ = false;
        return;
      }
      parked_ = target_.park(config_.soft_rest_speed_mps);
      return;
    }
    if (Distance(p) < config_.soft_wake_distance_m) Wake();
  }

  double Distance(const Eigen::Vector3d& p) const {
    return (p - p.cwiseMax(parked_lo_).cwiseMin(parked_hi_)).norm();
  }

  void Wake() {
    if (parked_) target_.unpark();
    parked_ = false;
    may_park_ = false;
  }

  void StepOnce(Phase phase) {
    if (may_park_) ParkOrWake();
    hand_->CommandGripper(gripper_speed_, hand_->gripper().force_limit_n);
    if (auto problem = world_->Step()) {
      unstable_ = true;
      throw Abort{FailureReason::kUnstable, "simulation unstable: " + *problem};
    }
    ++steps_;
    if (observer_) {
      observer_(phase == Phase::kApproach ? "approach" : phase == Phase::kClose ? "close" : "carry");
    }
    if (target_.soft_touches) {
      MeasureSoftContacts(phase);
    } else {
      MeasureContacts(phase);
    }
    if (fingers_on_object_ && grip_.contact_opening_m < 0) {
      grip_.contact_opening_m = hand_->Opening();
    }
    grip_.opening_m = hand_->Opening();
    if (phase != Phase::kApproach && target_.damage_check) {
      if (auto damage = target_.damage_check(grip_)) throw Abort{FailureReason::kDamaged, *damage};
    }
  }

  bool IsTarget(BodyId body) const {
    return std::find(target_.bodies.begin(), target_.bodies.end(), body) != target_.bodies.end();
  }

  void MeasureContacts(Phase phase) {
    const auto& fingers = hand_->fingers();
    const auto& others = hand_->non_fingers();
    const BodyId table = world_->table();
    double pad_force[2] = {0.0, 0.0};
    std::string collision;
    world_->ForEachContact([&](BodyId a, BodyId b, double force, double) {
      for (int side = 0; side < 2; ++side) {
        const BodyId robot_part = side == 0 ? a : b;
        const BodyId other = side == 0 ? b : a;
        const auto finger = std::find(fingers.begin(), fingers.end(), robot_part);
        const bool is_finger = finger != fingers.end();
        const bool is_body = std::find(others.begin(), others.end(), robot_part) != others.end();
        if (!is_finger && !is_body) continue;
        if (is_finger && IsTarget(other)) pad_force[finger - fingers.begin()] += force;
        if (phase != Phase::kApproach || force <= config_.collision_force_n) continue;
        const std::string part = (is_finger ? "a finger (" : "the arm or gripper body (") +
                                 world_->BodyName(robot_part) + ")";
        if (other == table) collision = part + " hit the table (" + FormatFixed(force, 1) + " N)";
        if (IsTarget(other)) collision = part + " pushed the object (" + FormatFixed(force, 1) + " N)";
      }
    });
    fingers_on_object_ = pad_force[0] > 0.0 && pad_force[1] > 0.0;
    grip_.grip_force_n = 0.5 * (pad_force[0] + pad_force[1]);
    if (phase != Phase::kApproach) max_grip_force_n_ = std::max(max_grip_force_n_, grip_.grip_force_n);
    if (!collision.empty()) throw Abort{FailureReason::kCollision, collision};
  }

  // Soft contacts are not in the manifolds: each finger either touches the body or not, and
  // the pads then push with the actuator's force. Pushing a soft body is never a collision.
  void MeasureSoftContacts(Phase phase) {
    const auto& fingers = hand_->fingers();
    fingers_on_object_ = target_.soft_touches(fingers[0]) && target_.soft_touches(fingers[1]);
    grip_.grip_force_n = fingers_on_object_ ? hand_->GripperForce() : 0.0;
    if (phase != Phase::kApproach) max_grip_force_n_ = std::max(max_grip_force_n_, grip_.grip_force_n);
    if (phase != Phase::kApproach) return;
    for (const BodyId part : hand_->non_fingers()) {
      const double force = world_->NormalForceBetween(part, world_->table());
      if (force > config_.collision_force_n) {
        throw Abort{FailureReason::kCollision, "the arm or gripper body (" + world_->BodyName(part) +
                                                   ") hit the table (" + FormatFixed(force, 1) + " N)"};
      }
    }
  }

  void FollowLine(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double speed,
                  Phase phase) {
    const CartesianLine line(from, to, speed, 0.2);
    const double dt = world_->time_step_s();
    const int n = static_cast<int>(std::ceil(line.duration_s() / dt));
    for (int k = 1; k <= n; ++k) {
      const Eigen::Isometry3d X_ref = line.X_WT(k * dt);
      Require(hand_->CommandTcp(X_ref, dt));
      StepOnce(phase);
      const double error = (hand_->X_WT().translation() - X_ref.translation()).norm();
      if (phase == Phase::kApproach && error > config_.tracking_error_m) {
        throw Abort{FailureReason::kCollision,
                    "the descent was blocked (TCP " + FormatFixed(error) + " m off its path)"};
      }
    }
  }

  void Hold(const Eigen::Isometry3d& X_WT, double duration) {
    const double dt = world_->time_step_s();
    const int n = static_cast<int>(std::ceil(duration / dt));
    const double w = 2.0 * M_PI * config_.shake_frequency_hz;
    for (int k = 1; k <= n; ++k) {
      Eigen::Isometry3d X_ref = X_WT;
      X_ref.translation().x() += config_.shake_amplitude_m * std::sin(w * k * dt);
      Require(hand_->CommandTcp(X_ref, dt));
      StepOnce(Phase::kCarry);
      if (Rise() < config_.success_lift_fraction * config_.lift_height_m) {
        throw Abort{FailureReason::kDropped, "lost the object after " + FormatFixed(k * dt, 2) +
                                                 " s of holding (rise " + FormatFixed(Rise()) + " m)"};
      }
    }
  }

  void Wait(double duration, Phase phase) {
    const double dt = world_->time_step_s();
    const int n = static_cast<int>(std::ceil(duration / dt));
    for (int k = 0; k < n; ++k) {
      hand_->HoldTcp();
      StepOnce(phase);
    }
  }

  void Close() {
    Wake();
    const auto& g = hand_->gripper();
    gripper_speed_ = -g.close_speed_mps;
    const double dt = world_->time_step_s();
    const int n = static_cast<int>(std::ceil(config_.close_timeout_s / dt));
    int slow = 0;
    // The mean-speed rule's openings of the last stall_steps + 1 steps, step k's at k % size.
    std::vector<double> openings(g.stall_on_mean_speed ? g.stall_steps + 1 : 0, hand_->Opening());
    for (int k = 1; k <= n; ++k) {
      hand_->HoldTcp();
      StepOnce(Phase::kClose);
      if (hand_->Opening() < 0.0005) break;  // fully closed
      if (g.stall_on_mean_speed) {
        openings[k % openings.size()] = hand_->Opening();
        const double closed_by = openings[(k + 1) % openings.size()] - hand_->Opening();
        const bool stalled = k >= g.stall_steps && closed_by < g.stall_speed_mps * g.stall_steps * dt;
        if (k * dt > 0.05 && stalled) break;
      } else {
        slow = (k * dt > 0.05 && hand_->OpeningRate() > -g.stall_speed_mps) ? slow + 1 : 0;
        if (slow >= g.stall_steps) break;
      }
    }
    if (hand_->Opening() < config_.missed_opening_m || !fingers_on_object_) {
      throw Abort{FailureReason::kMissed, "the fingers closed to " + FormatFixed(hand_->Opening()) +
                                              " m without holding the object"};
    }
  }

  void RunPhases() {
    const Eigen::Vector3d p = command_.p_WT;
    const double yaw = WrapHalfTurn(command_.yaw);
    const Eigen::Vector3d up(0.0, 0.0, config_.approach_height_m);
    const Eigen::Isometry3d X_above = TopDownPose(p + up, 0.0);
    const Eigen::Isometry3d X_pre = TopDownPose(p + up, yaw);
    const Eigen::Isometry3d X_grasp = TopDownPose(p, yaw);
    const Eigen::Isometry3d X_lift =
        TopDownPose(p + Eigen::Vector3d(0, 0, config_.lift_height_m), yaw);

    // Plan everything before moving: an unreachable grasp never starts.
    const GraspPoses poses{X_above, X_pre, X_grasp, X_lift};
    Require(hand_->Plan(poses));
    may_park_ = config_.soft_wake_distance_m > 0 && target_.park && target_.unpark && target_.bounds;
    const auto& g = hand_->gripper();
    gripper_speed_ = g.open_speed_mps;
    hand_->MoveToPreGrasp(poses, [this] { StepOnce(Phase::kApproach); });
    if (config_.preshape_to_width) {
      const double target = DescentOpening(config_, g.stroke_m, command_.width_m);
      gripper_speed_ = -g.close_speed_mps;
      const double dt = world_->time_step_s();
      for (int k = 0; k < static_cast<int>(1.0 / dt) && hand_->Opening() > target; ++k) {
        hand_->HoldTcp();
        StepOnce(Phase::kApproach);
      }
      gripper_speed_ = 0.0;
    }
    FollowLine(X_pre, X_grasp, config_.approach_speed_mps, Phase::kApproach);
    Wait(config_.settle_time_s, Phase::kApproach);
    Close();
    FollowLine(X_grasp, X_lift, config_.lift_speed_mps, Phase::kCarry);
    if (Rise() < config_.success_lift_fraction * config_.lift_height_m) {
      throw Abort{FailureReason::kSlipped,
                  "the object rose only " + FormatFixed(Rise()) + " m while the gripper lifted " +
                      FormatFixed(config_.lift_height_m) + " m"};
    }
    Hold(X_lift, config_.hold_time_s);
    if (!fingers_on_object_) {
      throw Abort{FailureReason::kDropped, "the object is no longer between the fingers"};
    }
  }

  World* world_;
  GraspEffector* hand_;
  const GraspTarget& target_;
  const GraspCommand& command_;
  const GraspSequenceConfig& config_;
  const StepObserver& observer_;
  double gripper_speed_ = 0.0;
  double z_rest_ = 0.0;
  double max_grip_force_n_ = 0.0;
  GripState grip_;
  bool fingers_on_object_ = false;
  bool unstable_ = false;
  bool may_park_ = false;  // a parkable soft target, not yet woken
  bool parked_ = false;
  Eigen::Vector3d parked_lo_ = Eigen::Vector3d::Zero(), parked_hi_ = Eigen::Vector3d::Zero();
  int steps_ = 0;
};

}  // namespace

GraspResult ExecuteGraspWith(World* world, GraspEffector* effector, const GraspTarget& target,
                             const GraspCommand& command, const GraspSequenceConfig& config,
                             const StepObserver& observer) {
  if (!command.p_WT.allFinite() || !std::isfinite(command.yaw) || !std::isfinite(command.width_m)) {
    throw std::invalid_argument("grasp command has a non-finite value");
  }
  if (command.width_m < 0.0) throw std::invalid_argument("grasp width must be >= 0 m");
  return Sequence(world, effector, target, command, config, observer).Run();
}

}  // namespace nasgrasp
