#include "sim/robot/ur5_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nasgrasp {
namespace {

constexpr double kVerifyTolerance = 1e-7;  // [m] and [rad]: a solution must reproduce the pose
constexpr double kSingularSine = 1e-9;

double WrapToPi(double angle) {
  angle = std::remainder(angle, 2.0 * M_PI);
  return angle <= -M_PI ? angle + 2.0 * M_PI : angle;
}

double PoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double position = (a.translation() - b.translation()).norm();
  const double rotation = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return std::max(position, rotation);
}

// Clamps a cosine that rounding pushed just outside [-1, 1]; NaN for a real miss.
double SafeAcos(double c) {
  if (c > 1.0 && c < 1.0 + 1e-10) c = 1.0;
  if (c < -1.0 && c > -1.0 - 1e-10) c = -1.0;
  return std::acos(c);  // NaN outside [-1, 1]
}

}  // namespace

bool JointLimits::Contains(const JointVector& q, double tolerance) const {
  for (int i = 0; i < 6; ++i) {
    if (q[i] < lower[i] - tolerance || q[i] > upper[i] + tolerance) return false;
  }
  return true;
}

Ur5Kinematics::Ur5Kinematics(const Ur5DhParameters& dh) : dh_(dh) {
  for (int i = 0; i < 6; ++i) {
    cos_alpha_[i] = std::cos(dh_.alpha[i]);
    sin_alpha_[i] = std::sin(dh_.alpha[i]);
  }
}

Eigen::Isometry3d Ur5Kinematics::DhTransform(int i, double theta) const {
  // A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), multiplied out.
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = cos_alpha_[i], sa = sin_alpha_[i];
  Eigen::Isometry3d A;
  A.matrix() << ct, -st * ca, st * sa, dh_.a[i] * ct,  //
      st, ct * ca, -ct * sa, dh_.a[i] * st,            //
      0.0, sa, ca, dh_.d[i],                           //
      0.0, 0.0, 0.0, 1.0;
  return A;
}

Eigen::Isometry3d Ur5Kinematics::FramePose(const JointVector& q, int k) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < k; ++i) X = X * DhTransform(i, q[i]);
  return X;
}

Eigen::Isometry3d Ur5Kinematics::Forward(const JointVector& q) const { return FramePose(q, 6); }

std::vector<JointVector> Ur5Kinematics::InverseAll(const Eigen::Isometry3d& X_BF) const {
  return Solve(X_BF, true);
}

bool Ur5Kinematics::Reproduces(const JointVector& q, const Eigen::Isometry3d& X_BF) const {
  return PoseError(Forward(q), X_BF) <= kVerifyTolerance;
}

std::vector<JointVector> Ur5Kinematics::Solve(const Eigen::Isometry3d& X_BF, bool verify) const {
  std::vector<JointVector> solutions;
  const Eigen::Vector3d p06 = X_BF.translation();
  const Eigen::Matrix3d R06 = X_BF.linear();
  const Eigen::Vector3d z6 = R06.col(2);
  const double d4 = dh_.d[3];
  const double d6 = dh_.d[5];
  const double a2 = dh_.a[1];
  const double a3 = dh_.a[2];

  // q1: the wrist centre p05 lies at distance d4 from the plane of joints 2-4 through the base.
  const Eigen::Vector3d p05 = p06 - d6 * z6;
  const double r = std::hypot(p05.x(), p05.y());
  if (r < std::abs(d4)) return solutions;  // inside the cylinder the shoulder offset cannot reach
  const double psi = std::atan2(p05.y(), p05.x());
  const double phi = SafeAcos(d4 / r);
  for (double s1 : {1.0, -1.0}) {
    const double q1 = psi + s1 * phi + M_PI / 2;
    const Eigen::Vector3d n1(std::sin(q1), -std::cos(q1), 0.0);  // common axis of joints 2-4
    // q5: the flange axis' component along that common axis.
    const double c5 = (p06.dot(n1) - d4) / d6;
    const double q5_abs = SafeAcos(c5);
    if (std::isnan(q5_abs)) continue;
    for (double s5 : {1.0, -1.0}) {
      const double q5 = s5 * q5_abs;
      const double sin5 = std::sin(q5);
      // q6: n1 seen from the flange is (s5 c6, -s5 s6, c5).
      const Eigen::Vector3d w = R06.transpose() * n1;
      const double q6 = std::abs(sin5) < kSingularSine
                            ? 0.0
                            : std::atan2(-w.y() / sin5, w.x() / sin5);
      // q2..q4: planar 3R chain in frame 1.
      const Eigen::Isometry3d X14 = DhTransform(0, q1).inverse() * X_BF *
                                    DhTransform(5, q6).inverse() * DhTransform(4, q5).inverse();
      const double px = X14.translation().x();
      const double py = X14.translation().y();
      const double c3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
      const double q3_abs = SafeAcos(c3);
      if (std::isnan(q3_abs)) continue;
      for (double s3 : {1.0, -1.0}) {
        const double q3 = s3 * q3_abs;
        const double q2 =
            std::atan2(py, px) - std::atan2(a3 * std::sin(q3), a2 + a3 * std::cos(q3));
        const double q234 = std::atan2(X14.linear()(1, 0), X14.linear()(0, 0));
        const double q4 = q234 - q2 - q3;
        JointVector q;
        q << WrapToPi(q1), WrapToPi(q2), WrapToPi(q3), WrapToPi(q4), WrapToPi(q5), WrapToPi(q6);
        if (verify && !Reproduces(q, X_BF)) continue;
        bool duplicate = false;
        for (const auto& other : solutions) {
          if ((other - q).cwiseAbs().maxCoeff() < 1e-9) duplicate = true;
        }
        if (!duplicate) solutions.push_back(q);
        if (q3_abs == 0.0) break;  // both elbow signs give the same solution
      }
      if (q5_abs == 0.0) break;
    }
    if (phi == 0.0) break;
  }
  return solutions;
}

std::optional<JointVector> UnwrapTowards(const JointVector& q, const JointVector& reference,
                                         const JointLimits& limits) {
  JointVector out;
  for (int i = 0; i < 6; ++i) {
    const double turns = std::round((reference[i] - q[i]) / (2.0 * M_PI));
    double best = std::numeric_limits<double>::quiet_NaN();
    for (double k = turns - 1; k <= turns + 1; k += 1.0) {
      const double candidate = q[i] + 2.0 * M_PI * k;
      if (candidate < limits.lower[i] - 1e-9 || candidate > limits.upper[i] + 1e-9) continue;
      if (std::isnan(best) || std::abs(candidate - reference[i]) < std::abs(best - reference[i])) {
        best = candidate;
      }
    }
    if (std::isnan(best)) return std::nullopt;
    out[i] = best;
  }
  return out;
}

bool Ur5Kinematics::IsElbowUp(const JointVector& q) const {
  const Eigen::Isometry3d X_B1 = FramePose(q, 1);
  const Eigen::Isometry3d X_B2 = X_B1 * DhTransform(1, q[1]);  // FramePose(q, 2), one product less
  const Eigen::Vector3d shoulder = X_B1.translation();
  const Eigen::Vector3d elbow = X_B2.translation();
  const Eigen::Vector3d wrist = (X_B2 * DhTransform(2, q[2])).translation();
  Eigen::Vector3d up = X_B1.linear().col(2).cross(wrist - shoulder);  // in the arm's plane
  if (up.z() < 0) up = -up;
  return (elbow - shoulder).dot(up) > 0.0;
}

std::optional<JointVector> Ur5Kinematics::InverseClosest(
    const Eigen::Isometry3d& X_BF, const JointVector& q_current, const JointLimits& limits,
    const std::function<bool(const JointVector&)>& accept) const {
  // Rank the unverified solutions and verify from the closest: the same answer as verifying
  // all of them first (InverseAll), with one forward kinematics a call instead of up to eight.
  struct Ranked {
    double distance;
    JointVector q, solution;  // unwrapped towards q_current; as solved (what is verified)
  };
  std::vector<Ranked> ranked;
  for (const JointVector& solution : Solve(X_BF, false)) {
    if (accept && !accept(solution)) continue;
    JointVector q = solution;
    // At the wrist singularity only q4 + q6 (or q4 - q6) matters: keep the current q6.
    if (std::abs(std::sin(q[4])) < kSingularSine) {
      const double shift = WrapToPi(q_current[5]) - q[5];
      q[5] += shift;
      q[3] += (std::cos(q[4]) > 0 ? -shift : shift);
    }
    const auto unwrapped = UnwrapTowards(q, q_current, limits);
    if (unwrapped) ranked.push_back({(*unwrapped - q_current).norm(), *unwrapped, solution});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) { return a.distance < b.distance; });
  for (const Ranked& r : ranked) {
    if (Reproduces(r.solution, X_BF)) return r.q;
  }
  return std::nullopt;
}

}  // namespace nasgrasp
