#pragma once
// Pinhole camera model. The camera convention, written down once:
//   camera frame C: X right, Y down, Z forward (the optical axis), origin at the optical centre;
//   pixel (u, v) = (column, row), and (0, 0) is the centre of the top-left pixel;
//   depth is the Z coordinate in C (not the range), in metres; 0 means "no return".
// Conversions to OpenGL's conventions happen only inside the renderer.

#include <Eigen/Geometry>
#include <string>

namespace nasgrasp {

struct CameraIntrinsics {
  int width = 640;       ///< [px]
  int height = 480;      ///< [px]
  double fx = 615.0;     ///< focal length [px]
  double fy = 615.0;
  double cx = 319.5;     ///< principal point [px]
  double cy = 239.5;
  double near_m = 0.05;  ///< clipping planes [m]
  double far_m = 4.0;
};

struct CameraConfig {
  CameraIntrinsics intrinsics;
  /// Pose of C in W. Default: eye-to-hand like a RealSense D435 (640x480, ~69 deg wide), 0.70 m
  /// straight above (0.5, 0) of the table, image up = +X of W (away from the robot).
  Eigen::Isometry3d X_WC = DefaultCameraPose();

  static Eigen::Isometry3d DefaultCameraPose();
  /// A camera at p_WC looking at p_WTarget, image "up" as close to `up_W` as possible.
  static Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WTarget,
                                  const Eigen::Vector3d& up_W);
  /// @throws std::invalid_argument naming the field when a value is out of range.
  void Validate() const;
};

/// Pixel (u, v) of a point given in C; only meaningful for Z > 0.
Eigen::Vector2d Project(const CameraIntrinsics& k, const Eigen::Vector3d& p_C);
/// The point in C seen at pixel (u, v) with depth z [m].
Eigen::Vector3d BackProject(const CameraIntrinsics& k, double u, double v, double depth_m);
/// The same point in W.
Eigen::Vector3d BackProjectToWorld(const CameraConfig& camera, double u, double v, double depth_m);

/// A grasp the detector found in the image, turned into a top-down grasp in W.
struct TopDownGrasp {
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();  ///< TCP [m]
  double yaw = 0.0;                                 ///< closing direction from X of W [rad]
  double width_m = 0.0;                             ///< opening between the jaws [m]
};

/// An image grasp at pixel (u, v) with closing-line angle `angle_rad` (from +u towards -v, see
/// model/grasp_postprocess.h) and `opening_px`, on a surface at `depth_m`, as a top-down grasp:
/// the TCP `descend_m` below the back-projected surface point but not below `min_tcp_z_m`.
TopDownGrasp ImageGraspToTopDown(const CameraConfig& camera, double u, double v, double angle_rad,
                                 double opening_px, double depth_m, double descend_m,
                                 double min_tcp_z_m);

}  // namespace nasgrasp
