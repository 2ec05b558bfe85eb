#pragma once
// Forward and analytic inverse kinematics of the UR5 from its DH parameters.
// Frames: B = the robot base (on the table, Z up), F = the tool flange (tool0), Z out of the flange.

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace nasgrasp {

using JointVector = Eigen::Matrix<double, 6, 1>;

/// Standard DH parameters [m, rad]; the defaults are the UR5's published values.
struct Ur5DhParameters {
  std::array<double, 6> d{0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  std::array<double, 6> a{0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  std::array<double, 6> alpha{M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};
};

/// Joint position limits [rad], one pair per joint.
struct JointLimits {
  JointVector lower = JointVector::Constant(-2.0 * M_PI);
  JointVector upper = JointVector::Constant(2.0 * M_PI);
  bool Contains(const JointVector& q, double tolerance = 1e-9) const;
};

class Ur5Kinematics {
 public:
  explicit Ur5Kinematics(const Ur5DhParameters& dh = {});

  /// Pose of the flange in the base frame, X_BF, for joint angles q [rad].
  Eigen::Isometry3d Forward(const JointVector& q) const;

  /// Pose of DH frame k (0 = base, 6 = flange) in the base frame; frame 2 sits on the elbow axis.
  Eigen::Isometry3d FramePose(const JointVector& q, int k) const;

  /// Every analytic solution (up to 8) for the flange pose X_BF, each angle in (-pi, pi].
  /// Solutions are verified by forward kinematics; an empty list means unreachable.
  std::vector<JointVector> InverseAll(const Eigen::Isometry3d& X_BF) const;

  /// The solution closest to q_current (each joint moved by whole turns towards q_current where
  /// the limits allow) that lies within `limits`; nullopt when the pose is unreachable within them.
  /// `q6_if_singular` is used for the wrist angle when the wrist is singular (sin q5 = 0).
  /// `accept`, when given, filters the solutions (e.g. IsElbowUp).
  std::optional<JointVector> InverseClosest(
      const Eigen::Isometry3d& X_BF, const JointVector& q_current, const JointLimits& limits,
      const std::function<bool(const JointVector&)>& accept = {}) const;

  /// Whether the elbow lies above the line from the shoulder to the wrist (in the arm's plane),
  /// whichever way the base is turned.
  bool IsElbowUp(const JointVector& q) const;

  const Ur5DhParameters& dh() const { return dh_; }

 private:
  Eigen::Isometry3d DhTransform(int i, double theta) const;
  /// The analytic solutions, each verified by forward kinematics when `verify`.
  std::vector<JointVector> Solve(const Eigen::Isometry3d& X_BF, bool verify) const;
  bool Reproduces(const JointVector& q, const Eigen::Isometry3d& X_BF) const;
  Ur5DhParameters dh_;
  double cos_alpha_[6], sin_alpha_[6];  // of dh_.alpha: IK calls DhTransform dozens of times a step
};

/// Shifts each joint of q by whole turns to be as close as possible to `reference` inside `limits`;
/// nullopt when some joint has no equivalent inside them.
std::optional<JointVector> UnwrapTowards(const JointVector& q, const JointVector& reference,
                                         const JointLimits& limits);

}  // namespace nasgrasp
