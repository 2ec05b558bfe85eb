#pragma once
// From a grasp found in a camera image to the top-down grasp command the robot executes, the one
// place where that happens (trials, the dataset generator and `nasgrasp detect`). The surface at
// the grasp centre is the nearest valid return in a small window (the object's top). The grasp
// depth then comes from the finger footprints (docs/experiments.md, "Grasp depth"): the depth
// image is read under each finger (pad thickness x width, at the opening the fingers have while
// they descend) and under the palm, and the TCP goes as deep as those surfaces allow with a
// clearance, never below the table limit. The finger check rejects a grasp whose fingers or palm
// would come down on the object, and the next-ranked grasp is tried.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "model/grasp_postprocess.h"
#include "sim/render/camera.h"
#include "sim/robot/grasp_executor.h"
#include "sim/render/renderer.h"
#include "sim/robot/robot.h"

namespace nasgrasp {

/// Where objects can stand: within the arm's reach on the table (the radii an experiment file's
/// poses must keep, experiments/experiment_file.cc) and below the arm's home pose. An oblique
/// camera also sees the arm: the crop is centred on what stands in this region, and a grasp
/// whose centre lies outside it (on the arm, beyond the table) is rejected.
struct ObjectRegion {
  double min_radius_m = 0.2, max_radius_m = 0.95;  ///< from the robot base's axis in W
  double max_height_m = 0.30;                      ///< above the table
  bool Contains(const Eigen::Vector3d& p_W) const {
    const double r = std::hypot(p_W.x(), p_W.y());
    return p_W.z() < max_height_m && r >= min_radius_m && r <= max_radius_m;
  }
};

/// What the planner knows about the gripper: its fingers and palm and how it descends.
struct GripperPlanning {
  GripperConfig gripper;
  GraspSequenceConfig sequence;
};

/// A pixel grasp as a command, or why there is none, with the surfaces it was planned from.
struct PixelGraspPlan {
  std::optional<GraspCommand> command;  ///< empty: `problem` says why
  bool planned = false;           ///< a surface was seen at the centre and `candidate` is set
  GraspCommand candidate;         ///< the command as planned, before the finger check
  std::string problem;
  double centre_z_m = 0.0;        ///< top of the surface at the grasp centre, in W [m]
  double between_z_m = -INFINITY; ///< highest surface between the fingers (what they close on)
  double finger_z_m[2] = {-INFINITY, -INFINITY};  ///< highest surface under each finger (-inf: none seen)
  double palm_z_m = -INFINITY;    ///< highest surface under the palm
  int rank = 0;                   ///< which of the detector's ranked grasps it is (0 = best)
};

/// The highest surface [m in W] in the vertical column over a horizontal rectangle (centre c,
/// half-extents along the unit direction `along` and across it), from the frame's depth: every
/// pixel whose back-projected point falls inside it counts, with its height read through the
/// 3 x 3 median of its neighbours' when `median`. -inf when none has a valid return.
double HighestSurface(const CameraConfig& camera, const RgbdFrame& frame, const Eigen::Vector2d& c,
                      const Eigen::Vector2d& along, double half_along, double half_across, bool median);

/// Whether config.footprint_filter asks for the 3 x 3 median. @throws std::invalid_argument for
/// a value other than "median" or "none".
bool MedianFootprints(const PixelGraspConfig& config);

/// The grasp on a surface seen at `surface_depth_m` [m] as a command in W: the TCP
/// config.descend_m below the back-projected surface point but not below config.min_tcp_z_m; the
/// jaws' image points (the opening along the closing line, angle from +u towards -v, see
/// model/grasp_postprocess.h) on the horizontal plane through that surface point give the yaw and
/// the opening in metres, clamped to [0, stroke_m]. The "centre" depth rule.
GraspCommand ImageGraspToCommand(const CameraConfig& camera, const PixelGrasp& grasp, double surface_depth_m,
                                 const PixelGraspConfig& config, double stroke_m);

/// The grasp planned on the frame's depth with config.grasp_depth's rule and, when
/// config.finger_check, rejected when a finger or the palm would come down on the object or the
/// fingertips would not reach below the top of what lies between the fingers.
PixelGraspPlan PlanPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame, const PixelGrasp& grasp,
                              const PixelGraspConfig& config, const GripperPlanning& gripper);

/// The first of the ranked `grasps` (at most config.finger_check_top_k, 1 without the finger
/// check) that plans to a command; the best one's plan when none does. `grasps` must not be empty.
PixelGraspPlan ChooseRankedGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                 const std::vector<PixelGrasp>& grasps, const PixelGraspConfig& config,
                                 const GripperPlanning& gripper);

}  // namespace nasgrasp
