#pragma once
// A picture of the grasp-depth rule for one planned grasp (docs/experiments.md, "Grasp depth"):
// the surface profile along the closing line read from the depth image, the two fingers and the
// palm where the plan puts them (at the descent opening), the TCP, and the finger check's verdict.
// `nasgrasp detect --camera` writes it for its best grasp as grasp_depth.png.

#include <opencv2/core.hpp>

#include "runner/trials/pixel_grasp_command.h"

namespace nasgrasp {

/// BGR image, 800 x 450 px. `plan` must come from PlanPixelGrasp with `config` on the same frame
/// (its candidate command is drawn whether or not the finger check accepted it).
cv::Mat DrawGraspDepthFigure(const CameraConfig& camera, const RgbdFrame& frame, const PixelGraspPlan& plan,
                             const PixelGraspConfig& config, const GripperPlanning& planning);

}  // namespace nasgrasp
