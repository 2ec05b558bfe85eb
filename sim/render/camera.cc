#include "sim/render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nasgrasp {

Eigen::Isometry3d CameraConfig::DefaultCameraPose() {
  return LookAt(Eigen::Vector3d(0.5, 0.0, 0.70), Eigen::Vector3d(0.5, 0.0, 0.0),
                Eigen::Vector3d::UnitX());
}

Eigen::Isometry3d CameraConfig::LookAt(const Eigen::Vector3d& p_WC,
                                       const Eigen::Vector3d& p_WTarget,
                                       const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d z = (p_WTarget - p_WC).normalized();
  // Y points down in the image: away from "up".
  Eigen::Vector3d y = -(up_W - up_W.dot(z) * z);
  if (y.norm() < 1e-9) throw std::invalid_argument("camera up vector is parallel to its view");
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p_WC;
  return X;
}

void CameraConfig::Validate() const {
  const auto& k = intrinsics;
  std::string problems;
  auto check = [&](bool ok, const std::string& message) {
    if (!ok) problems += (problems.empty() ? "" : "; ") + message;
  };
  check(k.width > 0 && k.width <= 8192, "camera.width must be in 1..8192 px");
  check(k.height > 0 && k.height <= 8192, "camera.height must be in 1..8192 px");
  check(k.fx > 0 && k.fy > 0, "camera.fx and camera.fy must be positive (px)");
  check(k.near_m > 0 && k.far_m > k.near_m, "camera.near must be > 0 and camera.far > near (m)");
  check(X_WC.linear().isUnitary(1e-6), "camera.X_WC rotation is not orthonormal");
  if (!problems.empty()) throw std::invalid_argument(problems);
}

std::vector<std::string> CameraPresetNames() { return {"overhead_d435", "cornell_kinect", "oblique_d435"}; }

CameraView CameraPresetView(const std::string& name) {
  const Eigen::Vector3d target(0.5, 0.0, 0.0);
  // A camera `range` from the target along an axis `tilt` from the vertical, on the +X side.
  auto from_far_side = [&](double range_m, double tilt_deg) -> Eigen::Vector3d {
    const double tilt = tilt_deg * M_PI / 180.0;
    return target + range_m * Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
  };
  CameraView view;
  view.target = target;
  if (name == "overhead_d435") {
    view.position = CameraConfig::DefaultCameraPose().translation();
  } else if (name == "cornell_kinect") {
    // Height 0.672 m and tilt 55.2 degrees: the mean over the 11 samples of the table plane
    // fitted (RANSAC, 1 cm) to each depth image back-projected with fx = 525.
    const double height_m = 0.672, tilt_deg = 55.2;
    view.position = from_far_side(height_m / std::cos(tilt_deg * M_PI / 180.0), tilt_deg);
    view.intrinsics.fx = view.intrinsics.fy = 525.0;
  } else if (name == "oblique_d435") {
    view.position = from_far_side(0.60, 35.0);
  } else {
    throw std::invalid_argument("unknown camera preset '" + name + "' (valid: overhead_d435, cornell_kinect, oblique_d435)");
  }
  return view;
}

Eigen::Vector2d Project(const CameraIntrinsics& k, const Eigen::Vector3d& p_C) {
  return Eigen::Vector2d(k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy);
}

Eigen::Vector3d BackProject(const CameraIntrinsics& k, double u, double v, double depth_m) {
  return Eigen::Vector3d((u - k.cx) / k.fx * depth_m, (v - k.cy) / k.fy * depth_m, depth_m);
}

Eigen::Vector3d BackProjectToWorld(const CameraConfig& camera, double u, double v,
                                   double depth_m) {
  return camera.X_WC * BackProject(camera.intrinsics, u, v, depth_m);
}

}  // namespace nasgrasp
