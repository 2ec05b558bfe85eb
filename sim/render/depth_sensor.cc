#include "sim/render/depth_sensor.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/depth_inpaint.h"

namespace nasgrasp {

namespace {

// Depth rounded to the nearest disparity step: d = f b / z, d -> step * round(d / step).
float Quantised(float z, const DepthSensorConfig& config) {
  const double fb = config.disparity_focal_px * config.projector_baseline_m;
  const double steps = std::round(fb / z / config.disparity_step_px);
  return steps > 0 ? static_cast<float>(fb / (steps * config.disparity_step_px)) : 0.0f;
}

// Holes inpainted as a network's input is (common/depth_inpaint.h); the valid pixels kept.
void FillHoles(int w, int h, std::vector<float>* depth) {
  cv::Mat d(h, w, CV_32FC1, depth->data());
  const cv::Mat holes = (d != d) | (d <= 0);
  const int n = cv::countNonZero(holes);
  if (n == 0 || n == static_cast<int>(d.total())) return;
  InpaintDepth(d, holes).copyTo(d, holes);
}

// The unit white noise blurred with a Gaussian of `sigma_px` and scaled back to unit standard
// deviation (by the kernel's root sum of squares, per axis).
void CorrelateNoise(double sigma_px, int w, int h, std::vector<double>* noise) {
  const cv::Mat kernel = cv::getGaussianKernel(2 * static_cast<int>(std::ceil(3 * sigma_px)) + 1, sigma_px, CV_64F);
  const double gain = cv::norm(kernel, cv::NORM_L2);  // std of one blurred axis of unit noise
  cv::Mat field(h, w, CV_64FC1, noise->data());
  cv::sepFilter2D(field, field, CV_64F, kernel, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
  field *= 1.0 / (gain * gain);
}

}  // namespace

DepthSensorConfig DepthSensorConfig::KinectV1(bool filled) {
  DepthSensorConfig c;
  c.enabled = true;
  c.projector_baseline_m = 0.075;
  c.disparity_step_px = 0.125;
  c.sigma_per_m2 = 0.0025;        // 4.6 mm at 1.2 m with the base 1 mm (docs/sensor.md)
  c.noise_correlation_px = 4.0;   // the real samples' depth is smooth from pixel to pixel
  c.filled = filled;
  return c;
}

void ApplyProjectorShadows(double fx_px, double baseline_m, int w, int h, std::vector<float>* depth) {
  for (int v = 0; v < h; ++v) {
    float* row = depth->data() + static_cast<std::size_t>(v) * w;
    double nearest = INFINITY;  // the smallest projector column u - f b / z seen right of u
    for (int u = w - 1; u >= 0; --u) {
      if (!(row[u] > 0.0f)) continue;
      const double column = u - fx_px * baseline_m / row[u];
      if (column >= nearest + 0.5) {
        row[u] = 0.0f;  // a nearer surface to the right hides it from the projector
      } else {
        nearest = std::min(nearest, column);
      }
    }
  }
}

namespace {

// The poorly seen surfaces of DepthSensorConfig (steep, dark, highlights) become holes. Their
// random numbers come after every other draw of the frame, and only when one is asked for, so
// frames without them are those of before.
void ApplyPoorReturns(const DepthSensorConfig& config, const std::vector<float>& clean, double fx_px,
                      std::mt19937_64* rng, RgbdFrame* frame) {
  const bool colour = frame->rgb.size() == frame->depth.size() * 3;
  const bool steep = config.steep_hole_probability > 0.0, dark = colour && config.dark_hole_probability > 0.0,
             highlight = colour && config.highlight_hole_probability > 0.0;
  if (!steep && !dark && !highlight) return;
  if (steep && !(fx_px > 0.0)) throw std::invalid_argument("ApplyDepthSensor: steep surfaces need the frame's focal length");
  const int w = frame->width, h = frame->height;
  const double cos_steep = std::cos(config.steep_angle_deg * M_PI / 180.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto at = [&](int u, int v) { return static_cast<double>(clean[static_cast<std::size_t>(v) * w + u]); };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double draw = uniform(*rng);
      const float z = clean[i];
      if (!(z > 0.0f) || !(frame->depth[i] > 0.0f)) continue;
      const std::uint8_t* c = &frame->rgb[i * 3];
      double p = 0.0;
      if (dark && 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2] < config.dark_level) p = std::max(p, config.dark_hole_probability);
      if (highlight && std::min({c[0], c[1], c[2]}) >= config.highlight_level) {
        p = std::max(p, config.highlight_hole_probability);
      }
      if (steep && u > 0 && v > 0 && u + 1 < w && v + 1 < h) {
        const double zx = at(u + 1, v), zxm = at(u - 1, v), zy = at(u, v + 1), zym = at(u, v - 1);
        if (zx > 0 && zxm > 0 && zy > 0 && zym > 0) {
          // The surface normal in C from the depth's slope per metre across the image, against
          // the ray through the pixel (the principal point taken at the image centre).
          const double gx = (zx - zxm) / 2.0 * fx_px / z, gy = (zy - zym) / 2.0 * fx_px / z;
          const Eigen::Vector3d n(-gx, -gy, 1.0), ray((u - 0.5 * (w - 1)) / fx_px, (v - 0.5 * (h - 1)) / fx_px, 1.0);
          if (std::abs(n.dot(ray)) / (n.norm() * ray.norm()) < cos_steep) p = std::max(p, config.steep_hole_probability);
        }
      }
      if (draw < p) frame->depth[i] = 0.0f;
    }
  }
}

}  // namespace

void ApplySelfFilter(const std::set<int>& body_ids, RgbdFrame* frame) {
  for (std::size_t i = 0; i < frame->depth.size(); ++i) {
    if (body_ids.count(frame->mask[i])) frame->depth[i] = 0.0f;
  }
}

void ApplyDepthSensor(const DepthSensorConfig& config, std::uint64_t seed,
                      const std::set<int>& transparent_ids, RgbdFrame* frame, double fx_px) {
  const int w = frame->width, h = frame->height;
  std::vector<float>& depth = frame->depth;
  if (config.transparent == DepthSensorConfig::Transparent::kHoles && !transparent_ids.empty()) {
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (transparent_ids.count(frame->mask[i])) depth[i] = 0.0f;
    }
  }
  if (!config.enabled) return;
  if (config.projector_baseline_m > 0.0) {
    if (!(fx_px > 0.0)) throw std::invalid_argument("ApplyDepthSensor: projector shadows need the frame's focal length");
    ApplyProjectorShadows(fx_px, config.projector_baseline_m, w, h, &depth);
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // Every random number for every pixel, in one order, so the stream does not depend on the scene.
  std::vector<double> noise(depth.size());  // [H,W] unit normal, then correlated when asked
  std::vector<double> edge_draw(depth.size()), invalid_draw(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    noise[i] = gauss(rng);
    edge_draw[i] = uniform(rng);
    invalid_draw[i] = uniform(rng);
  }
  if (config.noise_correlation_px > 0.0) CorrelateNoise(config.noise_correlation_px, w, h, &noise);
  const std::vector<float> clean = depth;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float z = clean[i];
      if (z <= 0.0f) continue;
      bool edge = false;
      const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float zn = clean[static_cast<std::size_t>(vv) * w + uu];
        if (zn <= 0.0f || std::abs(zn - z) > config.edge_jump_m) edge = true;
      }
      if ((edge && edge_draw[i] < config.edge_hole_probability) || invalid_draw[i] < config.invalid_fraction) {
        depth[i] = 0.0f;
        continue;
      }
      const double sigma = config.sigma_base_m + config.sigma_per_m2 * z * z;
      const float noisy = static_cast<float>(z + sigma * noise[i]);
      depth[i] = config.disparity_step_px > 0.0 ? Quantised(noisy, config) : noisy;
    }
  }
  ApplyPoorReturns(config, clean, fx_px, &rng, frame);
  if (config.filled) FillHoles(w, h, &depth);
}

}  // namespace nasgrasp
