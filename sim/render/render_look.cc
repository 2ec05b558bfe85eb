#include "sim/render/render_look.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "common/config_fields.h"
#include "common/seeding.h"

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

Eigen::Vector3d TurnHue(const Eigen::Vector3d& rgb, double degrees) {
  const double v = rgb.maxCoeff(), chroma = v - rgb.minCoeff();
  if (chroma <= 0.0) return rgb;
  // HSV hue in sextants [0, 6), from the largest channel.
  double h;
  if (v == rgb.x()) {
    h = std::fmod((rgb.y() - rgb.z()) / chroma + 6.0, 6.0);
  } else if (v == rgb.y()) {
    h = (rgb.z() - rgb.x()) / chroma + 2.0;
  } else {
    h = (rgb.x() - rgb.y()) / chroma + 4.0;
  }
  h = std::fmod(h + degrees / 60.0 + 12.0, 6.0);
  const double x = chroma * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = v - chroma;
  static const int kOrder[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
  const double parts[3] = {chroma, x, 0.0};  // the largest, the middle and the smallest channel
  const int* order = kOrder[static_cast<int>(h)];
  return Eigen::Vector3d(parts[order[0]] + m, parts[order[1]] + m, parts[order[2]] + m);
}

void DriftObjectSurface(const LookConfig& look, Eigen::Vector4f* rgba, Material* material) {
  const Eigen::Vector3d colour = TurnHue(rgba->head<3>().cast<double>(), look.object_hue_turn_deg);
  rgba->head<3>() = colour.cast<float>();
  material->second = TurnHue(material->second, look.object_hue_turn_deg);
  if (look.object_print_contrast > 0.0) {
    if (material->pattern == Material::Pattern::kPlain) material->pattern = Material::Pattern::kStripes;
    material->second = colour * (1.0 - look.object_print_contrast);
  }
  // The share of light reflected specularly in an energy-normalised Blinn-Phong lobe, whose peak
  // is (e + 8) / 8 times that share (5x at the default exponent 32): a gloss of 1 turns the
  // light's reflection into a highlight that saturates the sensor.
  material->specular = std::max(material->specular, look.object_gloss * (material->shininess + 8.0) / 8.0);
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
  // The neighbourhood's depth over the valid pixels only (normalised convolution), on a grid of
  // 4 x 4 blocks (the neighbourhood is 10-20 px wide): each block's sum of depths and count of
  // returns, both blurred, then divided; only the neighbourhood's depth comes back to full size.
  constexpr int kDown = 4;
  const int sw = (w + kDown - 1) / kDown, sh = (h + kDown - 1) / kDown;
  cv::Mat sums(sh, sw, CV_32F, cv::Scalar(0)), counts(sh, sw, CV_32F, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    const float* d_row = depth.data() + static_cast<std::size_t>(v) * w;
    float* s_row = sums.ptr<float>(v / kDown);
    float* c_row = counts.ptr<float>(v / kDown);
    for (int x = 0; x < sw; ++x) {
      float sum = 0.0f, count = 0.0f;
      for (int u = x * kDown; u < std::min(w, x * kDown + kDown); ++u) {
        sum += d_row[u] > 0 ? d_row[u] : 0.0f;
        count += d_row[u] > 0 ? 1.0f : 0.0f;
      }
      s_row[x] += sum;
      c_row[x] += count;
    }
  }
  const double small_sigma = std::max(0.5, sigma_px / kDown);
  cv::GaussianBlur(sums, sums, cv::Size(0, 0), small_sigma);
  cv::GaussianBlur(counts, counts, cv::Size(0, 0), small_sigma);
  cv::Mat small_around = sums / cv::max(counts, 1e-6f), around;
  small_around.setTo(0.0f, counts <= 1e-6f);  // no valid pixel near: nothing to compare with
  cv::resize(small_around, around, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  const float scale = static_cast<float>(strength / kFull_m);
  for (int v = 0; v < h; ++v) {
    const float* d_row = depth.data() + static_cast<std::size_t>(v) * w;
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

namespace {

// The standard normal's quantiles at (i + 0.5) / 4096 (by bisection on erfc, once): a draw is
// the entry at a uniform 12-bit index, so a frame's 921,600 draws cost a table lookup each.
// (std::normal_distribution cost 25 ms a 640 x 480 frame, more than drawing it.)
const std::array<float, 4096>& NormalQuantiles() {
  static const std::array<float, 4096> table = [] {
    std::array<float, 4096> q{};
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double p = (i + 0.5) / q.size();
      double lo = -8.0, hi = 8.0;
      for (int k = 0; k < 50; ++k) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      q[i] = static_cast<float>(0.5 * (lo + hi));
    }
    return q;
  }();
  return table;
}

}  // namespace

void ApplyColourSensor(const LookConfig& look, std::uint64_t seed, std::vector<std::uint8_t>* rgb) {
  const bool gains = look.white_balance != Eigen::Vector3d::Ones();
  if (!gains && look.colour_noise <= 0.0) return;
  const std::array<float, 4096>& quantiles = NormalQuantiles();
  const float gain[3] = {static_cast<float>(look.white_balance[0]), static_cast<float>(look.white_balance[1]),
                         static_cast<float>(look.white_balance[2])};
  const float sigma = static_cast<float>(look.colour_noise);
  std::uint64_t state = seed, bits = 0;
  int bits_left = 0;
  for (std::size_t i = 0; i < rgb->size(); ++i) {
    float value = (*rgb)[i] * gain[i % 3];
    if (sigma > 0.0f) {
      if (bits_left < 12) {
        bits = SplitMix64Next(&state);
        bits_left = 64;
      }
      value += sigma * quantiles[bits & 4095u];
      bits >>= 12;
      bits_left -= 12;
    }
    (*rgb)[i] = static_cast<std::uint8_t>(std::clamp(value + 0.5f, 0.0f, 255.0f));  // rounded
  }
}

}  // namespace nasgrasp
