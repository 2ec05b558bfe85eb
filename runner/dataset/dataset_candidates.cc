#include "runner/dataset/dataset_candidates.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <utility>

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

bool IsObject(const std::vector<BodyId>& ids, std::uint16_t value) {
  return std::find(ids.begin(), ids.end(), BodyId{value}) != ids.end();
}

// z of (b - a) x (c - a): > 0 when c lies left of a -> b (image axes: u right, v down).
long Cross(const std::pair<int, int>& a, const std::pair<int, int>& b, const std::pair<int, int>& c) {
  return static_cast<long>(b.first - a.first) * (c.second - a.second) -
         static_cast<long>(b.second - a.second) * (c.first - a.first);
}

// The convex hull of `points` (u, v), counter-clockwise in (u, v), by Andrew's monotone chain.
std::vector<std::pair<int, int>> ConvexHull(std::vector<std::pair<int, int>> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<std::pair<int, int>> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

std::vector<int> OutlinePixelsOffObjects(const RgbdFrame& frame, BodyId id, const std::vector<BodyId>& ids) {
  std::vector<std::pair<int, int>> points;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (BodyId{frame.id_at(u, v)} == id) points.push_back({u, v});
    }
  }
  const auto hull = ConvexHull(points);
  std::vector<int> inside;
  if (hull.size() < 3) return inside;
  int u0 = frame.width, u1 = 0, v0 = frame.height, v1 = 0;
  for (const auto& [u, v] : hull) {
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      if (IsObject(ids, frame.id_at(u, v))) continue;
      bool in = true;
      for (std::size_t i = 0; i < hull.size() && in; ++i) in = Cross(hull[i], hull[(i + 1) % hull.size()], {u, v}) >= 0;
      if (in) inside.push_back(v * frame.width + u);
    }
  }
  return inside;
}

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
    if (IsObject(object_ids, frame.mask[i])) object_pixels.push_back(i);
  }
  std::vector<std::pair<int, int>> outline_pixels;  // (pixel, index of the object it lies in)
  if (config.hull_fraction > 0) {
    for (std::size_t o = 0; o < object_ids.size(); ++o) {
      for (int pixel : OutlinePixelsOffObjects(frame, object_ids[o], object_ids)) {
        outline_pixels.push_back({pixel, static_cast<int>(o)});
      }
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto pick = [&](std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(unit(rng) * n)); };
  std::vector<DenseCandidate> out;
  int planned = 0;
  for (std::size_t k = 0; planned < config.planned && static_cast<int>(out.size()) < config.max_draws; ++k) {
    PixelGrasp g;
    int aimed_at = -1;  // set for a centre inside an outline: its object
    if (k < drawn.size()) {
      g = drawn[k];
    } else if (!object_pixels.empty() && !config.opening_fractions.empty()) {
      int pixel = object_pixels[pick(object_pixels.size())];
      // Drawn only when the share is set, so that without it the stream is sim_v10's.
      if (config.hull_fraction > 0 && !outline_pixels.empty() && unit(rng) < config.hull_fraction) {
        std::tie(pixel, aimed_at) = outline_pixels[pick(outline_pixels.size())];
      }
      g.u = pixel % w;
      g.v = pixel / w;
      g.angle_rad = M_PI * (unit(rng) - 0.5);
      g.opening_px = config.opening_fractions[pick(config.opening_fractions.size())] * stroke_px;
    } else {
      break;  // nothing to aim at
    }
    DenseCandidate c;
    c.grasp = g;
    c.target = aimed_at >= 0 ? aimed_at : TargetAt(frame, object_ids, g.u, g.v, config.target_search_px);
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
