#include "model/grasp_postprocess.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nasgrasp {

FloatImage GaussianBlur(const FloatImage& image, double sigma) {
  if (sigma <= 0.0) return image;
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    kernel[i + radius] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
    sum += kernel[i + radius];
  }
  for (auto& k : kernel) k = static_cast<float>(k / sum);
  const int w = image.width, h = image.height;
  FloatImage tmp = image, out = image;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      float acc = 0.0f;
      for (int i = -radius; i <= radius; ++i) acc += kernel[i + radius] * image.at(std::clamp(u + i, 0, w - 1), v);
      tmp.at(u, v) = acc;
    }
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      float acc = 0.0f;
      for (int i = -radius; i <= radius; ++i) acc += kernel[i + radius] * tmp.at(u, std::clamp(v + i, 0, h - 1));
      out.at(u, v) = acc;
    }
  }
  return out;
}

std::vector<PixelGrasp> ExtractGrasps(const FloatImage& quality, const FloatImage& cos2,
                                      const FloatImage& sin2, const FloatImage& width,
                                      const PostprocessConfig& config) {
  for (const FloatImage* map : {&cos2, &sin2, &width}) {
    if (map->width != quality.width || map->height != quality.height) {
      throw std::invalid_argument("grasp maps differ in size");
    }
  }
  const FloatImage q = GaussianBlur(quality, config.quality_sigma_px);
  const FloatImage c = GaussianBlur(cos2, config.angle_sigma_px);
  const FloatImage s = GaussianBlur(sin2, config.angle_sigma_px);
  const FloatImage wd = GaussianBlur(width, config.width_sigma_px);
  const int w = q.width, h = q.height, r = std::max(1, config.min_peak_distance_px);

  // Candidates: 3x3 local maxima above the threshold, then greedy suppression so that kept
  // peaks are at least r apart.
  struct Peak {
    int u, v;
    float value;
  };
  std::vector<Peak> peaks;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float value = q.at(u, v);
      if (value < config.quality_threshold) continue;
      bool is_max = true;
      for (int dv = -1; dv <= 1 && is_max; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du || dv) && uu >= 0 && vv >= 0 && uu < w && vv < h && q.at(uu, vv) > value) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) peaks.push_back({u, v, value});
    }
  }
  std::vector<PixelGrasp> grasps;
  for (const Peak& p : peaks) {
    PixelGrasp g;
    g.u = p.u;
    g.v = p.v;
    g.quality = p.value;
    double angle = 0.5 * std::atan2(s.at(p.u, p.v), c.at(p.u, p.v));
    if (angle > M_PI / 2) angle -= M_PI;  // keep (-pi/2, pi/2] despite rounding at the seam
    if (angle <= -M_PI / 2) angle += M_PI;
    g.angle_rad = angle;
    g.opening_px = std::max(0.0, static_cast<double>(wd.at(p.u, p.v))) * config.width_scale_px;
    g.jaw_px = g.opening_px * config.jaw_ratio;
    grasps.push_back(g);
  }
  return KeepBestSeparated(std::move(grasps), config.top_k, r);
}

std::vector<PixelGrasp> KeepBestSeparated(std::vector<PixelGrasp> candidates, int top_k,
                                          double min_distance_px) {
  std::sort(candidates.begin(), candidates.end(), [](const PixelGrasp& a, const PixelGrasp& b) {
    return a.quality != b.quality ? a.quality > b.quality : (a.v != b.v ? a.v < b.v : a.u < b.u);
  });
  std::vector<PixelGrasp> kept;
  for (const auto& g : candidates) {
    if (static_cast<int>(kept.size()) >= top_k) break;
    bool near = false;
    for (const auto& k : kept) near = near || std::hypot(k.u - g.u, k.v - g.v) < min_distance_px;
    if (!near) kept.push_back(g);
  }
  return kept;
}

}  // namespace nasgrasp
