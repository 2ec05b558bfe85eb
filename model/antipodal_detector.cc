#include "model/antipodal_detector.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace nasgrasp {

namespace {

// The objects: pixels clearly above the table (the farthest large surface); holes count as free
// space. Empty when the image has no valid depth.
FloatImage ObjectMask(const FloatImage& raw_depth, const AntipodalConfig& config) {
  const int w = raw_depth.width, h = raw_depth.height;
  // Sensor noise makes specks stand out of the table: a median filter removes them (holes stay
  // holes where most of the window is a hole).
  FloatImage depth = raw_depth;
  if (config.median_px >= 3) {
    cv::Mat in(h, w, CV_32FC1, const_cast<float*>(raw_depth.data.data())), out;
    cv::medianBlur(in, out, config.median_px >= 5 ? 5 : 3);
    depth.data.assign(out.ptr<float>(), out.ptr<float>() + out.total());
  }
  std::vector<float> valid;
  for (float z : depth.data) {
    if (z > 0 && std::isfinite(z)) valid.push_back(z);
  }
  if (valid.empty()) return {};
  const std::size_t nth = std::min(valid.size() - 1, static_cast<std::size_t>(config.table_percentile * valid.size()));
  std::nth_element(valid.begin(), valid.begin() + nth, valid.end());
  const double table = valid[nth];
  std::vector<float> mask(depth.data.size(), 0.0f);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const float z = depth.data[i];
    mask[i] = (z > 0 && z < table - config.object_height_m) ? 1.0f : 0.0f;
  }
  if (config.median_px >= 3) {
    // Opening: isolated pixels are not objects.
    cv::Mat m(h, w, CV_32FC1, mask.data());
    cv::morphologyEx(m, m, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  }
  return FloatImage{w, h, mask};
}

// The mask and its smoothed copy, whose gradient gives the outline's normals.
struct Outline {
  const FloatImage& mask;
  FloatImage smooth;

  bool Inside(int u, int v) const {
    return u >= 0 && v >= 0 && u < mask.width && v < mask.height &&
           mask.data[static_cast<std::size_t>(v) * mask.width + u] > 0.5f;
  }
  bool Inside(double u, double v) const {
    return Inside(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
  }
  // Outward normal of the outline at (u, v): minus the gradient of the smoothed mask.
  std::pair<double, double> Normal(int u, int v) const {
    const int w = mask.width, h = mask.height;
    const int u0 = std::clamp(u - 1, 0, w - 1), u1 = std::clamp(u + 1, 0, w - 1);
    const int v0 = std::clamp(v - 1, 0, h - 1), v1 = std::clamp(v + 1, 0, h - 1);
    const double gx = smooth.at(u1, v) - smooth.at(u0, v), gy = smooth.at(u, v1) - smooth.at(u, v0);
    const double n = std::hypot(gx, gy);
    return n > 1e-6 ? std::pair<double, double>{-gx / n, -gy / n} : std::pair<double, double>{0, 0};
  }
};

// The grasp through (u, v) along `angle`, when the object's width there fits the gripper, both
// jaws land on free space and the outline faces the closing line within the friction cone.
std::optional<PixelGrasp> CandidateAt(const Outline& outline, double u, double v, double angle,
                                      const AntipodalConfig& config) {
  const double du = std::cos(angle), dv = -std::sin(angle);
  // Walk to the object's edge in both directions along the closing line.
  double extent[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    double t = 0;
    while (outline.Inside(u + sign * t * du, v + sign * t * dv)) {
      t += 1.0;
      if (2 * t > config.max_opening_px) return std::nullopt;
    }
    extent[side] = t;
    // The jaw lands beyond the contact: that strip must be free.
    for (double s = t; s < t + config.jaw_margin_px; s += 1.0) {
      if (outline.Inside(u + sign * s * du, v + sign * s * dv)) return std::nullopt;
    }
  }
  const double width = extent[0] + extent[1];
  if (width + 2 * config.jaw_margin_px > config.max_opening_px) return std::nullopt;
  // Antipodal: the outline normals at both contacts align with the closing line.
  double alignment = 1.0;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const int cu = static_cast<int>(std::lround(u + sign * (extent[side] - 1) * du));
    const int cv = static_cast<int>(std::lround(v + sign * (extent[side] - 1) * dv));
    const auto n = outline.Normal(cu, cv);
    alignment = std::min(alignment, sign * (n.first * du + n.second * dv));
  }
  if (alignment < std::cos(config.friction_cone_rad)) return std::nullopt;
  // Score: centred between the contacts, well aligned, narrow.
  const double centring = 1.0 - std::abs(extent[0] - extent[1]) / std::max(1.0, width);
  PixelGrasp g;
  g.u = u + 0.5 * (extent[0] - extent[1]) * du;
  g.v = v + 0.5 * (extent[0] - extent[1]) * dv;
  g.angle_rad = angle;
  g.opening_px = width + 2 * config.jaw_margin_px;
  g.jaw_px = config.jaw_px;
  g.quality = centring * alignment * (1.0 - 0.5 * width / config.max_opening_px);
  return g;
}

}  // namespace

std::vector<PixelGrasp> DetectAntipodalGrasps(const FloatImage& raw_depth, const AntipodalConfig& config) {
  const FloatImage mask = ObjectMask(raw_depth, config);
  if (mask.data.empty()) return {};
  const Outline outline{mask, GaussianBlur(mask, 1.5)};
  std::vector<PixelGrasp> candidates;
  for (int v = 0; v < mask.height; v += config.stride_px) {
    for (int u = 0; u < mask.width; u += config.stride_px) {
      if (!outline.Inside(u, v)) continue;
      for (int a = 0; a < config.angles; ++a) {
        const double angle = -M_PI / 2 + M_PI * (a + 1) / config.angles;  // (-pi/2, pi/2]
        if (auto g = CandidateAt(outline, u, v, angle, config)) candidates.push_back(*g);
      }
    }
  }
  return KeepBestSeparated(std::move(candidates), config.top_k, config.min_distance_px);
}

double MedianValidDepth(const FloatImage& depth) {
  std::vector<float> valid;
  valid.reserve(depth.data.size());
  for (float d : depth.data) {
    if (d > 0 && std::isfinite(d)) valid.push_back(d);
  }
  if (valid.empty()) return 0.0;
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  return valid[valid.size() / 2];
}

std::vector<PixelGrasp> DetectAntipodalGraspsForStroke(const FloatImage& depth, double fx_px, double stroke_m,
                                                       AntipodalConfig config) {
  const double z = MedianValidDepth(depth);
  if (z > 0) config.max_opening_px = stroke_m * fx_px / z;
  return DetectAntipodalGrasps(depth, config);
}

}  // namespace nasgrasp
