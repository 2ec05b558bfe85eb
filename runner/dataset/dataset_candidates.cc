#include "runner/dataset/dataset_candidates.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "model/antipodal_detector.h"

namespace nasgrasp {
namespace {

// The object a grasp centred at (u, v) is aimed at: the one seen there, else the nearest one seen
// within `radius` pixels.
int TargetAt(const RgbdFrame& frame, const std::vector<BodyId>& ids, double u, double v, int radius) {
  const int cu = std::clamp(static_cast<int>(std::lround(u)), 0, frame.width - 1);
  const int cv = std::clamp(static_cast<int>(std::lround(v)), 0, frame.height - 1);
  int best = -1, best_d2 = radius * radius + 1;
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      const int x = cu + du, y = cv + dv, d2 = du * du + dv * dv;
      if (x < 0 || y < 0 || x >= frame.width || y >= frame.height || d2 >= best_d2) continue;
      const auto found = std::find(ids.begin(), ids.end(), BodyId{frame.id_at(x, y)});
      if (found == ids.end()) continue;
      best = static_cast<int>(found - ids.begin());
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

std::vector<DenseCandidate> DrawDenseCandidates(const CandidateConfig& config, const PixelGraspConfig& pixel_grasp,
                                           const GripperPlanning& planning, const CameraConfig& camera,
                                           const RgbdFrame& frame, const std::vector<BodyId>& object_ids,
                                           std::uint64_t seed) {
  const int w = frame.width, h = frame.height;
  const FloatImage depth{w, h, frame.depth};
  const double stroke_m = planning.gripper.stroke_m;
  const double median = MedianValidDepth(depth);
  const double stroke_px = median > 0 ? stroke_m * camera.intrinsics.fx / median : AntipodalConfig{}.max_opening_px;
  AntipodalConfig antipodal;
  antipodal.top_k = config.antipodal;
  antipodal.min_distance_px = config.antipodal_min_distance_px;
  std::vector<PixelGrasp> drawn = DetectAntipodalGraspsForStroke(depth, camera.intrinsics.fx, stroke_m, antipodal);

  std::vector<int> object_pixels;
  for (int i = 0; i < w * h; ++i) {
    if (std::find(object_ids.begin(), object_ids.end(), BodyId{frame.mask[i]}) != object_ids.end()) {
      object_pixels.push_back(i);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto pick = [&](std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(unit(rng) * n)); };
  std::vector<DenseCandidate> out;
  int planned = 0;
  for (std::size_t k = 0; planned < config.planned && static_cast<int>(out.size()) < config.max_draws; ++k) {
    PixelGrasp g;
    if (k < drawn.size()) {
      g = drawn[k];
    } else if (!object_pixels.empty() && !config.opening_fractions.empty()) {
      const int pixel = object_pixels[pick(object_pixels.size())];
      g.u = pixel % w;
      g.v = pixel / w;
      g.angle_rad = M_PI * (unit(rng) - 0.5);
      g.opening_px = config.opening_fractions[pick(config.opening_fractions.size())] * stroke_px;
    } else {
      break;  // nothing to aim at
    }
    DenseCandidate c;
    c.grasp = g;
    c.target = TargetAt(frame, object_ids, g.u, g.v, config.target_search_px);
    if (c.target >= 0) {
      c.plan = PlanPixelGrasp(camera, frame, g, pixel_grasp, planning);
    } else {
      c.plan.problem = "no object within " + std::to_string(config.target_search_px) + " px of the centre";
    }
    planned += c.plan.command.has_value();
    out.push_back(c);
  }
  return out;
}

}  // namespace nasgrasp
