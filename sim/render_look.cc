#include "sim/render_look.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/config_fields.h"

namespace nasgrasp {

bool LookConfig::operator==(const LookConfig& o) const { return DiffFields(*this, o).empty(); }

LookConfig RealisticLook() {
  LookConfig look;
  look.textures = true;
  look.srgb = true;
  look.ambient_occlusion = 0.35;
  look.colour_noise = 2.0;
  return look;
}

DrawnLook DrawLook(std::uint64_t seed, int object_count) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto colour = [&] { return Eigen::Vector3d(u(0.05, 0.95), u(0.05, 0.95), u(0.05, 0.95)); };
  using P = Material::Pattern;
  DrawnLook drawn;
  LookConfig& look = drawn.look;
  look.textures = true;
  const P tables[] = {P::kWood, P::kCloth, P::kPaper, P::kChecks, P::kNoise, P::kPlain};
  look.table.pattern = tables[static_cast<int>(u(0, 6)) % 6];
  look.table.second = look.table.pattern == P::kWood ? Eigen::Vector3d(u(0.2, 0.4), u(0.12, 0.25), u(0.05, 0.15)) : colour();
  look.table.scale_m = u(0.005, 0.04);
  look.srgb = true;
  look.ambient_occlusion = u(0.0, 0.5);
  look.white_balance = Eigen::Vector3d(u(0.9, 1.1), 1.0, u(0.9, 1.1));
  look.colour_noise = u(0.0, 4.0);
  drawn.shadows = u(0, 1) < 0.5;
  for (int i = 0; i < object_count; ++i) {
    Material m;
    m.pattern = static_cast<P>(static_cast<int>(u(0, 8)) % 8);
    m.second = colour();
    m.scale_m = u(0.005, 0.04);
    m.specular = u(0, 1) < 0.5 ? 0.0 : u(0.1, 0.6);
    m.shininess = u(16.0, 128.0);
    drawn.objects.push_back(m);
  }
  return drawn;
}

void ApplyAmbientOcclusion(double strength, double fx_px, int w, int h, const std::vector<float>& depth,
                           std::vector<std::uint8_t>* rgb) {
  constexpr double kRadius_m = 0.015;  // the neighbourhood: about 1.5 cm on the surface
  constexpr double kFull_m = 0.06;     // a dip this deep below the neighbourhood is fully occluded
  constexpr std::size_t kMedianStride = 7;  // the median depth from every 7th pixel: the scale only
  if (strength <= 0.0 || w <= 0 || h <= 0) return;
  std::vector<float> valid_depths;
  for (std::size_t i = 0; i < depth.size(); i += kMedianStride) {
    if (depth[i] > 0) valid_depths.push_back(depth[i]);
  }
  if (valid_depths.empty()) return;
  std::nth_element(valid_depths.begin(), valid_depths.begin() + valid_depths.size() / 2, valid_depths.end());
  const double median = valid_depths[valid_depths.size() / 2];
  const double sigma_px = std::max(1.0, kRadius_m * fx_px / median);
  // The neighbourhood's depth over the valid pixels only (normalised convolution), at a quarter
  // of the resolution: the neighbourhood is 10-20 px wide, and the blur at full size cost more
  // than the frame's drawing. Only the neighbourhood's depth comes back to full size.
  cv::Mat z(h, w, CV_32F, const_cast<float*>(depth.data()));
  cv::Mat valid = cv::Mat(z > 0) / 255;
  valid.convertTo(valid, CV_32F);
  constexpr int kDown = 4;
  cv::Mat weighted = z.mul(valid), small_weighted, small_valid, around;
  const cv::Size small((w + kDown - 1) / kDown, (h + kDown - 1) / kDown), kernel(0, 0);
  cv::resize(weighted, small_weighted, small, 0, 0, cv::INTER_AREA);
  cv::resize(valid, small_valid, small, 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(small_weighted, small_weighted, kernel, std::max(0.5, sigma_px / kDown));
  cv::GaussianBlur(small_valid, small_valid, kernel, std::max(0.5, sigma_px / kDown));
  cv::Mat small_around = small_weighted / cv::max(small_valid, 1e-6f);
  small_around.setTo(0.0f, small_valid <= 1e-6f);  // no valid pixel near: nothing to compare with
  cv::resize(small_around, around, z.size(), 0, 0, cv::INTER_LINEAR);
  const float scale = static_cast<float>(strength / kFull_m);
  for (int v = 0; v < h; ++v) {
    const float* d_row = z.ptr<float>(v);
    const float* a_row = around.ptr<float>(v);
    std::uint8_t* px = rgb->data() + static_cast<std::size_t>(v) * w * 3;
    for (int u = 0; u < w; ++u, px += 3) {
      const float d = d_row[u], a = a_row[u];
      if (!(d > 0) || !(a > 0) || d <= a) continue;  // not behind its surroundings
      const float factor = 1.0f - std::min(static_cast<float>(strength), (d - a) * scale);
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(px[c] * factor + 0.5f);
    }
  }
}

void ApplyColourSensor(const LookConfig& look, std::uint64_t seed, std::vector<std::uint8_t>* rgb) {
  const bool gains = look.white_balance != Eigen::Vector3d::Ones();
  if (!gains && look.colour_noise <= 0.0) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, look.colour_noise);
  for (std::size_t i = 0; i < rgb->size(); ++i) {
    double value = (*rgb)[i] * look.white_balance[static_cast<int>(i % 3)];
    if (look.colour_noise > 0.0) value += noise(rng);
    (*rgb)[i] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
  }
}

}  // namespace nasgrasp
