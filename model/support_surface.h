#pragma once
// The surface the objects stand on, fitted to a depth image, so that depth can be given to the
// network as height above that surface: the same for a camera looking straight down at a table
// (the simulated scenes) and for one looking at it from an angle (Cornell's Kinect, whose table
// spans half a metre of depth across a crop while the objects on it are a few centimetres tall).

#include <opencv2/core.hpp>

namespace nasgrasp {

struct SupportSurfaceConfig {
  int iterations = 5;         ///< reweighted fits; each keeps the pixels close to the last one
  double min_band_m = 0.002;  ///< inlier band never narrower than this
  int stride = 2;             ///< fit on every stride-th pixel in each direction
};

/// A surface 1/z(u, v) = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2 (u, v in [-1, 1] over the
/// image) fitted robustly to the depth (CV_32FC1 metres; pixels <= 0 are ignored): a
/// least-squares fit, then refits on the pixels within 2.5 robust standard deviations (in depth)
/// of the previous one, so that the objects (in front of the surface) stop pulling on it. In
/// inverse depth because a plane's pinhole depth is exactly linear there; the quadratic terms
/// take up Cornell's depth being the range along the ray rather than z. Returns the surface's
/// depth as a CV_32FC1 image of the input's size (the depth itself when too few pixels are valid).
/// @throws std::invalid_argument when the depth is empty or not CV_32FC1.
cv::Mat FitSupportSurface(const cv::Mat& depth, const SupportSurfaceConfig& config = {});

}  // namespace nasgrasp
