#pragma once
// From a grasp found in a camera image to the top-down grasp command the robot executes: the
// surface under the grasp centre is read from the depth image (the nearest valid return in a
// small window, i.e. the object's top), the TCP goes a fixed depth below it, the closing line is
// projected onto the table plane.

#include "model/grasp_postprocess.h"
#include "sim/camera.h"
#include "sim/grasp_executor.h"
#include "sim/renderer.h"

namespace nasgrasp {

struct PixelGraspConfig {
  double descend_m = 0.02;     ///< TCP below the surface seen at the grasp centre
  double min_tcp_z_m = 0.017;  ///< never lower (the fingertips stop 15 mm below the TCP)
  int window_px = 2;           ///< half-size of the window the surface depth is read from
};

/// @returns nothing when no valid depth lies in the window.
std::optional<GraspCommand> CommandFromPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                                  const PixelGrasp& grasp,
                                                  const PixelGraspConfig& config = {});

/// The median valid depth of the frame [m] (0 when none): the scale at which a stroke in metres
/// becomes pixels.
double MedianDepth(const RgbdFrame& frame);

}  // namespace nasgrasp
