#include "model/grasp_rectangle.h"

#include <algorithm>
#include <cmath>

namespace nasgrasp {
namespace {

double WrapHalfTurn(double a) {
  a = std::remainder(a, M_PI);
  return a <= -M_PI / 2 ? a + M_PI : a;
}

double SignedArea(const std::vector<Point2>& p) {
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % p.size()];
    area += a.u * b.v - b.u * a.v;
  }
  return 0.5 * area;
}

// Sutherland-Hodgman: clips `subject` by the half-plane left of the directed edge a->b.
std::vector<Point2> ClipByEdge(const std::vector<Point2>& subject, const Point2& a, const Point2& b) {
  auto side = [&](const Point2& p) { return (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u); };
  std::vector<Point2> out;
  for (std::size_t i = 0; i < subject.size(); ++i) {
    const Point2& p = subject[i];
    const Point2& q = subject[(i + 1) % subject.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      out.push_back({p.u + t * (q.u - p.u), p.v + t * (q.v - p.v)});
    }
  }
  return out;
}

}  // namespace

std::array<Point2, 4> GraspRectangle::Corners() const {
  // Image v points down: the closing direction (cos a, -sin a) in (u, v).
  const double cu = std::cos(angle_rad), cv = -std::sin(angle_rad);
  const double au = cu * opening_px / 2, av = cv * opening_px / 2;  // along the closing line
  const double ju = -cv * jaw_px / 2, jv = cu * jaw_px / 2;         // across it
  return {Point2{u - au - ju, v - av - jv}, Point2{u + au - ju, v + av - jv},
          Point2{u + au + ju, v + av + jv}, Point2{u - au + ju, v - av + jv}};
}

GraspRectangle GraspRectangle::FromCorners(const std::array<Point2, 4>& c) {
  GraspRectangle r;
  r.u = 0.25 * (c[0].u + c[1].u + c[2].u + c[3].u);
  r.v = 0.25 * (c[0].v + c[1].v + c[2].v + c[3].v);
  const double du = c[1].u - c[0].u, dv = c[1].v - c[0].v;
  r.angle_rad = WrapHalfTurn(std::atan2(-dv, du));
  r.opening_px = std::hypot(du, dv);
  r.jaw_px = std::hypot(c[2].u - c[1].u, c[2].v - c[1].v);
  return r;
}

GraspRectangle GraspRectangle::FromPixelGrasp(const PixelGrasp& g) {
  return GraspRectangle{g.u, g.v, WrapHalfTurn(g.angle_rad), g.opening_px, g.jaw_px};
}

double ConvexIntersectionArea(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  std::vector<Point2> clip = b;
  if (SignedArea(clip) < 0) std::reverse(clip.begin(), clip.end());
  std::vector<Point2> result = a;
  for (std::size_t i = 0; i < clip.size() && !result.empty(); ++i) {
    result = ClipByEdge(result, clip[i], clip[(i + 1) % clip.size()]);
  }
  return result.size() < 3 ? 0.0 : std::abs(SignedArea(result));
}

double RectangleIoU(const GraspRectangle& a, const GraspRectangle& b) {
  const auto ca = a.Corners(), cb = b.Corners();
  const double inter = ConvexIntersectionArea({ca.begin(), ca.end()}, {cb.begin(), cb.end()});
  const double uni = a.Area() + b.Area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double GraspAngleDifference(double a_rad, double b_rad) {
  return std::abs(WrapHalfTurn(a_rad - b_rad));
}

bool MatchesAny(const GraspRectangle& prediction, const std::vector<GraspRectangle>& truths,
                const RectangleMetric& metric, double* best_iou) {
  bool hit = false;
  double best = 0.0;
  for (const auto& truth : truths) {
    const double iou = RectangleIoU(prediction, truth);
    best = std::max(best, iou);
    if (iou > metric.min_iou &&
        GraspAngleDifference(prediction.angle_rad, truth.angle_rad) < metric.max_angle_rad) {
      hit = true;
    }
  }
  if (best_iou != nullptr) *best_iou = best;
  return hit;
}

}  // namespace nasgrasp
