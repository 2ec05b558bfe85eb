#pragma once
// From the network's output maps to ranked grasps in pixels. Plain C++ on float images (no
// LibTorch), so it is fast to compile and easy to test against hand-made maps.
// Angle convention (image): theta is the direction of the gripper's closing line, measured from
// the +u axis (right) towards -v (up), i.e. counter-clockwise as seen in the image, in
// (-pi/2, pi/2]. The maps hold cos(2 theta) and sin(2 theta), which removes the 180-degree
// ambiguity of a symmetric gripper.

#include <vector>

namespace nasgrasp {

/// A row-major single-channel image. [H,W] float32
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> data;
  float at(int u, int v) const { return data[static_cast<std::size_t>(v) * width + u]; }
  float& at(int u, int v) { return data[static_cast<std::size_t>(v) * width + u]; }
};

/// Every constant of the post-processing.
struct PostprocessConfig {
  double quality_sigma_px = 2.0;  ///< Gaussian smoothing of the quality map (0 = none)
  double angle_sigma_px = 2.0;    ///< smoothing of the cos/sin maps (wrap-safe)
  double width_sigma_px = 1.0;
  int min_peak_distance_px = 10;  ///< two grasps are at least this far apart
  double quality_threshold = 0.2; ///< peaks below this are ignored
  int top_k = 5;
  double width_scale_px = 150.0;  ///< opening [px] = width map value x this (GG-CNN's convention)
  double jaw_ratio = 0.5;         ///< jaw size [px] = opening x this
};

struct PixelGrasp {
  double u = 0.0, v = 0.0;   ///< centre [px], (0, 0) = centre of the top-left pixel
  double angle_rad = 0.0;    ///< see the convention above
  double opening_px = 0.0;   ///< distance between the jaws
  double jaw_px = 0.0;       ///< jaw size (the rectangle's other side)
  double quality = 0.0;
};

/// The top-k grasps, best first. All four maps must have the same size.
/// @throws std::invalid_argument when they do not.
std::vector<PixelGrasp> ExtractGrasps(const FloatImage& quality, const FloatImage& cos2,
                                      const FloatImage& sin2, const FloatImage& width,
                                      const PostprocessConfig& config = {});

/// Ranks `candidates` by quality (ties: top row, then left column first) and keeps up to `top_k`
/// of them, each at least `min_distance_px` from every better one.
std::vector<PixelGrasp> KeepBestSeparated(std::vector<PixelGrasp> candidates, int top_k,
                                          double min_distance_px);

/// Separable Gaussian blur with edge clamping.
FloatImage GaussianBlur(const FloatImage& image, double sigma_px);

}  // namespace nasgrasp
