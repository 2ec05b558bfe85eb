#pragma once
// Filling depth holes the one way the project does it (a network's input, model/preprocess.cc,
// and the sensor model's `filled` variant, sim/render/depth_sensor.cc): OpenCV's Navier-Stokes
// inpainting on the depth scaled to [0, 1] by its valid range, scaled back. Header-only: it needs
// OpenCV, which the libraries that call it link and common/ does not.

#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>

#include <algorithm>

namespace nasgrasp {

/// `depth` ([H,W] float32 metres) with the pixels of `holes` (8-bit mask, non-zero = hole)
/// inpainted; every pixel goes through the [0, 1] scaling, so valid ones change by float rounding
/// only. Precondition: `holes` marks some pixels but not all.
inline cv::Mat InpaintDepth(const cv::Mat& depth, const cv::Mat& holes) {
  double lo, hi;
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, ~holes);
  cv::Mat scaled = (depth - lo) / std::max(1e-6, hi - lo), filled;
  scaled.setTo(0.0f, holes);
  cv::inpaint(scaled, holes, filled, 3, cv::INPAINT_NS);
  return filled * (hi - lo) + lo;
}

}  // namespace nasgrasp
