#pragma once
// Time-parameterised reference motions for the arm: joint-space moves and straight Cartesian
// lines of the TCP, both with a quintic (rest-to-rest, zero acceleration at the ends) time scaling.

#include <Eigen/Geometry>
#include <optional>

#include "sim/robot/ur5_kinematics.h"

namespace nasgrasp {

/// s(t) in [0, 1] for t in [0, duration]: 10 tau^3 - 15 tau^4 + 6 tau^5, and its rate [1/s].
struct QuinticScaling {
  double duration_s = 1.0;
  double s(double t) const;
  double s_dot(double t) const;
  /// The peak of s_dot is 1.875 / duration.
  static constexpr double kPeakRate = 1.875;
};

/// A joint-space move between two configurations; the duration keeps every joint at or below
/// `speed_fraction` of its velocity limit.
class JointMove {
 public:
  JointMove(const JointVector& q_start, const JointVector& q_goal,
            const JointVector& velocity_limits, double speed_fraction, double min_duration_s);
  double duration_s() const { return scaling_.duration_s; }
  JointVector q(double t) const;
  JointVector qd(double t) const;

 private:
  JointVector q_start_, delta_;
  QuinticScaling scaling_;
};

/// A straight line of the TCP from X_WT_start to X_WT_goal (position interpolated linearly,
/// orientation by slerp) at a peak speed of `speed_mps`.
class CartesianLine {
 public:
  CartesianLine(const Eigen::Isometry3d& X_WT_start, const Eigen::Isometry3d& X_WT_goal,
                double speed_mps, double min_duration_s);
  double duration_s() const { return scaling_.duration_s; }
  Eigen::Isometry3d X_WT(double t) const;

 private:
  Eigen::Isometry3d start_, goal_;
  QuinticScaling scaling_;
};

/// A top-down TCP pose: Z pointing down (-Z of W), the closing direction (Y of T) at `yaw` [rad]
/// from X of W, the TCP at p_WT.
Eigen::Isometry3d TopDownPose(const Eigen::Vector3d& p_WT, double yaw);

}  // namespace nasgrasp
