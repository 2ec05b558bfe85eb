#include "sim/robot/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nasgrasp {

double QuinticScaling::s(double t) const {
  const double tau = std::clamp(t / duration_s, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double QuinticScaling::s_dot(double t) const {
  const double tau = std::clamp(t / duration_s, 0.0, 1.0);
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / duration_s;
}

JointMove::JointMove(const JointVector& q_start, const JointVector& q_goal,
                     const JointVector& velocity_limits, double speed_fraction,
                     double min_duration_s)
    : q_start_(q_start), delta_(q_goal - q_start) {
  if (!(speed_fraction > 0.0 && speed_fraction <= 1.0)) {
    throw std::invalid_argument("JointMove speed_fraction must be in (0, 1]");
  }
  double duration = min_duration_s;
  for (int i = 0; i < 6; ++i) {
    duration = std::max(duration, QuinticScaling::kPeakRate * std::abs(delta_[i]) /
                                      (speed_fraction * velocity_limits[i]));
  }
  scaling_.duration_s = duration;
}

JointVector JointMove::q(double t) const { return q_start_ + scaling_.s(t) * delta_; }

JointVector JointMove::qd(double t) const { return scaling_.s_dot(t) * delta_; }

CartesianLine::CartesianLine(const Eigen::Isometry3d& X_WT_start,
                             const Eigen::Isometry3d& X_WT_goal, double speed_mps,
                             double min_duration_s)
    : start_(X_WT_start), goal_(X_WT_goal) {
  if (!(speed_mps > 0.0)) throw std::invalid_argument("CartesianLine speed must be positive");
  const double length = (goal_.translation() - start_.translation()).norm();
  scaling_.duration_s = std::max(min_duration_s, QuinticScaling::kPeakRate * length / speed_mps);
}

Eigen::Isometry3d CartesianLine::X_WT(double t) const {
  const double s = scaling_.s(t);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * start_.translation() + s * goal_.translation();
  const Eigen::Quaterniond q0(start_.linear());
  const Eigen::Quaterniond q1(goal_.linear());
  X.linear() = q0.slerp(s, q1).toRotationMatrix();
  return X;
}

Eigen::Isometry3d TopDownPose(const Eigen::Vector3d& p_WT, double yaw) {
  const Eigen::Vector3d y(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p_WT;
  return X;
}

}  // namespace nasgrasp
