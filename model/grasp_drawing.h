#pragma once
// Drawing grasp rectangles on images for people: jaw sides thick, opening sides thin.

#include <opencv2/core.hpp>

#include "model/grasp_rectangle.h"

namespace nasgrasp {

/// Draws `grasp` on a CV_8UC3 BGR image; `bgr` is the line colour.
void DrawGraspRectangle(cv::Mat* image, const GraspRectangle& grasp, const cv::Scalar& bgr);

}  // namespace nasgrasp
