#pragma once
// From a grasp found in a camera image to the top-down grasp command the robot executes, the one
// place where that happens (trials, the dataset generator and `nasgrasp detect`): the surface
// under the grasp centre is read from the depth image (the nearest valid return in a small window,
// i.e. the object's top), the TCP goes a fixed depth below it, the closing line is projected onto
// the table plane and the opening is clamped to the gripper's stroke.

#include <optional>

#include "model/grasp_postprocess.h"
#include "sim/camera.h"
#include "sim/grasp_executor.h"
#include "sim/renderer.h"

namespace nasgrasp {

/// The grasp on a surface seen at `surface_depth_m` [m] as a command in W: the TCP
/// config.descend_m below the back-projected surface point but not below config.min_tcp_z_m, the
/// image closing line (angle from +u towards -v, see model/grasp_postprocess.h) projected onto
/// the table, the opening in metres clamped to [0, stroke_m].
GraspCommand ImageGraspToCommand(const CameraConfig& camera, const PixelGrasp& grasp, double surface_depth_m,
                                 const PixelGraspConfig& config, double stroke_m);

/// ImageGraspToCommand at the surface read from the frame's depth.
/// @returns nothing when no valid depth lies in the window.
std::optional<GraspCommand> CommandFromPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                                  const PixelGrasp& grasp, const PixelGraspConfig& config,
                                                  double stroke_m);

}  // namespace nasgrasp
