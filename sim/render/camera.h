#pragma once
// Pinhole camera model. The camera convention, written down once:
//   camera frame C: X right, Y down, Z forward (the optical axis), origin at the optical centre;
//   pixel (u, v) = (column, row), and (0, 0) is the centre of the top-left pixel;
//   depth is the Z coordinate in C (not the range), in metres; 0 means "no return".
// Conversions to OpenGL's conventions happen only inside the renderer.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/field_checks.h"

namespace nasgrasp {

struct CameraIntrinsics {
  int width = 640;       ///< [px]
  int height = 480;      ///< [px]
  double fx = 615.0;     ///< focal length [px]
  double fy = 615.0;
  double cx = 319.5;     ///< principal point [px]; default: the image centre
  double cy = 239.5;
  double near_m = 0.05;  ///< clipping planes [m]
  double far_m = 4.0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("width", &width, AtLeast{1});
    a->Visit("height", &height, AtLeast{1});
    if (!a->Has("cx")) cx = (width - 1) / 2.0;
    if (!a->Has("cy")) cy = (height - 1) / 2.0;
    a->Visit("fx", &fx, Positive{});
    a->Visit("fy", &fy, Positive{});
    a->Visit("cx", &cx);
    a->Visit("cy", &cy);
    a->Visit("near", &near_m, Positive{});
    a->Visit("far", &far_m, Positive{});
  }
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

/// A named viewpoint: where the camera is, the point it looks at (both in W) and its intrinsics.
struct CameraView {
  Eigen::Vector3d position, target;  ///< [m]
  CameraIntrinsics intrinsics;
};

/// The camera presets: overhead_d435, cornell_kinect, oblique_d435.
std::vector<std::string> CameraPresetNames();
/// - overhead_d435: today's default, a D435-like 640 x 480, fx = fy = 615, 0.70 m straight above
///   (0.5, 0).
/// - cornell_kinect: a Kinect-like 640 x 480 with fx = fy = 525 (the Kinect v1 colour camera),
///   0.672 m above the table, its axis 55.2 degrees from the vertical, looking at (0.5, 0) from
///   the far side of the workspace (+X): the table plane fitted to the 11 real Cornell depth
///   images (docs/sensor.md).
/// - oblique_d435: the D435 0.60 m from (0.5, 0), its axis 35 degrees from the vertical, from +X.
/// @throws std::invalid_argument for an unknown name, listing the valid ones.
CameraView CameraPresetView(const std::string& name);

/// Pixel (u, v) of a point given in C; only meaningful for Z > 0.
Eigen::Vector2d Project(const CameraIntrinsics& k, const Eigen::Vector3d& p_C);
/// The point in C seen at pixel (u, v) with depth z [m].
Eigen::Vector3d BackProject(const CameraIntrinsics& k, double u, double v, double depth_m);
/// The same point in W.
Eigen::Vector3d BackProjectToWorld(const CameraConfig& camera, double u, double v, double depth_m);

/// How a grasp found in an image becomes a top-down grasp (runner/trials/pixel_grasp_command.h): the
/// TCP height from the depth seen at the grasp centre.
struct PixelGraspConfig {
  /// "footprints": the TCP goes as deep as the surfaces under the fingers and the palm allow
  /// (docs/experiments.md); "centre": descend_m below the surface at the grasp centre.
  std::string grasp_depth = "footprints";
  double descend_m = 0.02;     ///< "centre" rule: TCP below the surface seen at the grasp centre [m]
  double min_tcp_z_m = 0.017;  ///< never lower (the fingertips stop 15 mm below the TCP) [m]
  int window_px = 2;           ///< half-size of the window the surface depth is read from [px]
  double finger_clearance_m = 0.005;  ///< fingertips and palm stay this far above what is under them [m]
  /// How the surfaces under the fingers, the palm and between the fingers are read: "median":
  /// each pixel's height is the median of its 3 x 3 neighbourhood before the highest is taken;
  /// "none": the plain highest return, the rule the shipped networks' training set (sim_v2) was
  /// labelled with.
  std::string footprint_filter = "median";
  /// A finger footprint whose highest surface is at most this high is the bare table, and the
  /// fingertips may go down to the table limit (min_tcp_z_m) there [m]; 0: off (as sim_v2 was labelled).
  /// The default is 5 sigma of the trials' sensor noise at 0.70 m after the 3 x 3 median.
  double table_band_m = 0.004;
  /// The finger footprints are read this much wider on every side [m]. 0 measured best on the
  /// target trials (docs/experiments.md): wider rejects more good grasps than it saves.
  double footprint_margin_m = 0.0;
  /// Reject a grasp whose fingers would come down on the object, and try the detector's next one.
  bool finger_check = true;
  int finger_check_top_k = 5;  ///< how many of the detector's ranked grasps are tried
  /// "pixel": the TCP above the surface point the grasp's centre pixel sees; "view_middle": that
  /// point moved, along the camera's horizontal viewing direction, to the middle of the object
  /// seen there (an oblique camera sees an object's front face, whose points lie off the object's
  /// middle; looking straight down nothing moves); "closing_middle": moved along the jaws' closing
  /// line to the middle of the object points seen on it, so that the open fingers clear the
  /// object on both sides. docs/experiments.md, "Grasp centre".
  std::string grasp_centre = "closing_middle";
  double centre_reach_m = 0.10;  ///< "view_middle", "closing_middle": object points this far along count [m]
};

}  // namespace nasgrasp
