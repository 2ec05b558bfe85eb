#include "runner/trials/pixel_grasp_command.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/text_format.h"

namespace nasgrasp {
namespace {

constexpr double kMinOverlap_m = 0.01;      // fingertips at least this far below the top (or half its height)

// The nearest valid depth in the window around the grasp centre, 0 when there is none.
double CentreSurfaceDepth(const RgbdFrame& frame, const PixelGrasp& grasp, int window_px) {
  const int u0 = static_cast<int>(std::lround(grasp.u)), v0 = static_cast<int>(std::lround(grasp.v));
  double surface = 0.0;
  for (int v = v0 - window_px; v <= v0 + window_px; ++v) {
    for (int u = u0 - window_px; u <= u0 + window_px; ++u) {
      if (u < 0 || v < 0 || u >= frame.width || v >= frame.height) continue;
      const double d = frame.depth_at(u, v);
      if (d > 0 && std::isfinite(d) && (surface == 0.0 || d < surface)) surface = d;
    }
  }
  return surface;
}

// The lowest the fingertips may go over a footprint whose highest surface is `finger_z`:
// `finger_clearance_m` above it, or down to the table limit (min_tcp_z_m) when that surface is
// the bare table, within `table_band_m` of z = 0 (the sensor's noise on it).
double FingertipFloor(double finger_z, const PixelGraspConfig& config, const GripperConfig& g) {
  const bool table = config.table_band_m > 0 && finger_z <= config.table_band_m;
  return table ? config.min_tcp_z_m - g.tip_below_tcp_m : finger_z + config.finger_clearance_m;
}

// Why the fingers or the palm cannot go where the command puts them ("" when they can): the
// fingertips must stay above FingertipFloor of what is under each finger, the palm
// `finger_clearance_m` above what is under it, and the fingertips must reach below the top of
// what lies between the fingers (by 1 cm, or half of its height when it is lower than 2 cm).
std::string FingerProblem(const PixelGraspPlan& plan, double tcp_z, const PixelGraspConfig& config,
                          const GripperConfig& g) {
  const double tips = tcp_z - g.tip_below_tcp_m;
  const double top = plan.between_z_m;
  const double reach = std::isfinite(top) ? top - std::min(kMinOverlap_m, 0.5 * std::max(0.0, top)) : INFINITY;
  const double deepest = std::min(tips, reach) + 1e-9;  // where the fingertips must be able to go
  const double finger = std::max(plan.finger_z_m[0], plan.finger_z_m[1]);
  if (FingertipFloor(finger, config, g) > deepest) {
    return "a finger would come down on a surface " + Millimetres(finger, 0) + " high (the object between the fingers is " +
           Millimetres(top, 0) + " high)";
  }
  if (plan.palm_z_m + config.finger_clearance_m - g.palm_above_tcp_m - g.tip_below_tcp_m > deepest) {
    return "the palm would come down on a surface " + Millimetres(plan.palm_z_m, 0) + " high";
  }
  if (tips > reach + 1e-9) {
    return "the fingertips (at " + Millimetres(tips, 0) + ") would not reach below the top of what lies between them (" +
           Millimetres(top, 0) + ")";
  }
  return "";
}

// p_WS moved along the horizontal unit direction `dir` to the middle of the object points seen in
// a slab around that line (`half_width_m` across it, up to `reach_m` on either side along it, more
// than 8 mm above the table): between the 3rd and the 97th percentile of their positions along the
// line, so that a few noisy table returns do not count. p_WS unchanged where fewer than 30 points
// are seen there (no object, or one too thin to stand out of the sensor noise).
Eigen::Vector3d MiddleAlong(const CameraConfig& camera, const RgbdFrame& frame, const Eigen::Vector3d& p_WS,
                            const Eigen::Vector2d& dir, double half_width_m, double reach_m) {
  constexpr double kObjectAbove_m = 0.008, kTail = 0.03;
  constexpr std::size_t kMinPoints = 30;
  const Eigen::Vector2d across(-dir.y(), dir.x());
  std::vector<double> along;  // object points' positions along `dir`, relative to p_WS [m]
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const double d = frame.depth_at(u, v);
      if (!(d > 0) || !std::isfinite(d)) continue;
      const Eigen::Vector3d p = BackProjectToWorld(camera, u, v, d);
      if (p.z() <= kObjectAbove_m) continue;
      const Eigen::Vector2d r = (p - p_WS).head<2>();
      const double s = r.dot(dir);
      if (std::abs(r.dot(across)) <= half_width_m && std::abs(s) <= reach_m) along.push_back(s);
    }
  }
  if (along.size() < kMinPoints) return p_WS;
  std::sort(along.begin(), along.end());
  const double lo = along[static_cast<std::size_t>(kTail * (along.size() - 1))];
  const double hi = along[static_cast<std::size_t>((1.0 - kTail) * (along.size() - 1))];
  Eigen::Vector3d moved = p_WS;
  moved.head<2>() += 0.5 * (lo + hi) * dir;
  return moved;
}

// "view_middle": along the camera's horizontal viewing direction (unchanged when the camera looks
// straight down at p_WS). "closing_middle": along the jaws' closing line, so that both fingers
// meet what lies between them at once. Object points up to config.centre_reach_m away count.
Eigen::Vector2d GraspCentre(const CameraConfig& camera, const RgbdFrame& frame, const Eigen::Vector3d& p_WS,
                            const GraspCommand& command, const PixelGraspConfig& config, const GripperConfig& g) {
  if (config.grasp_centre == "pixel") return command.p_WT.head<2>();
  if (config.grasp_centre == "closing_middle") {
    const Eigen::Vector2d closing(std::cos(command.yaw), std::sin(command.yaw));
    return MiddleAlong(camera, frame, p_WS, closing, 0.5 * g.pad_width_m, config.centre_reach_m).head<2>();
  }
  if (config.grasp_centre != "view_middle") {
    throw std::invalid_argument("grasp_centre must be pixel, view_middle or closing_middle, got '" +
                                config.grasp_centre + "'");
  }
  Eigen::Vector2d view = (p_WS - camera.X_WC.translation()).head<2>();
  if (view.norm() < 0.05 * (p_WS - camera.X_WC.translation()).norm()) return command.p_WT.head<2>();  // straight down
  return MiddleAlong(camera, frame, p_WS, view.normalized(), 0.5 * g.pad_width_m, config.centre_reach_m).head<2>();
}

}  // namespace

bool MedianFootprints(const PixelGraspConfig& config) {
  if (config.footprint_filter != "median" && config.footprint_filter != "none") {
    throw std::invalid_argument("footprint_filter must be median or none, got '" + config.footprint_filter + "'");
  }
  return config.footprint_filter == "median";
}

double HighestSurface(const CameraConfig& camera, const RgbdFrame& frame, const Eigen::Vector2d& c,
                      const Eigen::Vector2d& along, double half_along, double half_across, bool median) {
  constexpr double kColumnTop_m = 0.35;  // pixels whose rays cross the column below this are read
  const Eigen::Vector2d across(-along.y(), along.x());
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const double z : {0.0, kColumnTop_m}) {
    for (const double sa : {-1.0, 1.0}) {
      for (const double sc : {-1.0, 1.0}) {
        const Eigen::Vector2d p = c + sa * half_along * along + sc * half_across * across;
        const Eigen::Vector3d p_C = X_CW * Eigen::Vector3d(p.x(), p.y(), z);
        if (p_C.z() <= 0) continue;
        const Eigen::Vector2d px = Project(camera.intrinsics, p_C);
        lo = lo.cwiseMin(px);
        hi = hi.cwiseMax(px);
      }
    }
  }
  // The pixels' points in W over the rectangle's image box and a 1 px border (NaN: no return).
  const int u0 = std::max(0, static_cast<int>(std::floor(lo.x())) - 1), u1 = std::min(frame.width - 1, static_cast<int>(std::ceil(hi.x())) + 1);
  const int v0 = std::max(0, static_cast<int>(std::floor(lo.y())) - 1), v1 = std::min(frame.height - 1, static_cast<int>(std::ceil(hi.y())) + 1);
  if (u1 < u0 || v1 < v0) return -INFINITY;
  const int w = u1 - u0 + 1, h = v1 - v0 + 1;
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(w) * h, Eigen::Vector3d::Constant(NAN));
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const double d = frame.depth_at(u, v);
      if (d > 0 && std::isfinite(d)) points[(v - v0) * w + (u - u0)] = BackProjectToWorld(camera, u, v, d);
    }
  }
  double highest = -INFINITY;
  double heights[9];
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d& p = points[y * w + x];
      if (std::isnan(p.z())) continue;
      const Eigen::Vector2d r = p.head<2>() - c;
      if (std::abs(r.dot(along)) > half_along || std::abs(r.dot(across)) > half_across) continue;
      if (!median) {
        highest = std::max(highest, p.z());
        continue;
      }
      // The height as the median of the valid returns in the pixel's 3 x 3 neighbourhood: the
      // sensor's noise no longer lifts the maximum of a few hundred pixels by 3 sigma, and a
      // surface 2 px wide (a cup's rim) still counts.
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          const double z = points[yy * w + xx].z();
          if (!std::isnan(z)) heights[n++] = z;
        }
      }
      std::nth_element(heights, heights + n / 2, heights + n);
      highest = std::max(highest, heights[n / 2]);
    }
  }
  return highest;
}

// Where the camera ray through pixel (u, v) meets the horizontal plane z = height_m in W; the
// ray's point at `fallback_depth_m` when it runs (almost) parallel to the plane.
Eigen::Vector3d RayOnHorizontalPlane(const CameraConfig& camera, double u, double v, double height_m,
                                     double fallback_depth_m) {
  const Eigen::Vector3d origin = camera.X_WC.translation();
  const Eigen::Vector3d ray = BackProjectToWorld(camera, u, v, 1.0) - origin;  // at Z_C = 1 m
  if (std::abs(ray.z()) < 1e-9) return BackProjectToWorld(camera, u, v, fallback_depth_m);
  return origin + ((height_m - origin.z()) / ray.z()) * ray;
}

GraspCommand ImageGraspToCommand(const CameraConfig& camera, const PixelGrasp& grasp, double surface_depth_m,
                                 const PixelGraspConfig& config, double stroke_m) {
  const double u = grasp.u, v = grasp.v;
  const Eigen::Vector3d p_WS = BackProjectToWorld(camera, u, v, surface_depth_m);  // the surface seen
  GraspCommand command;
  command.p_WT = p_WS - Eigen::Vector3d(0, 0, config.descend_m);
  command.p_WT.z() = std::max(command.p_WT.z(), config.min_tcp_z_m);
  // The jaws' image points, on the horizontal plane through the surface seen (v grows
  // downwards): the closing line and the opening of a top-down grasp, also from an oblique view.
  // Looking straight down this is the plane at the surface's depth.
  const double du = std::cos(grasp.angle_rad), dv = -std::sin(grasp.angle_rad), half = 0.5 * grasp.opening_px;
  const Eigen::Vector3d a = RayOnHorizontalPlane(camera, u - half * du, v - half * dv, p_WS.z(), surface_depth_m);
  const Eigen::Vector3d b = RayOnHorizontalPlane(camera, u + half * du, v + half * dv, p_WS.z(), surface_depth_m);
  if ((b - a).head<2>().norm() > 1e-9) {
    command.yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  } else {  // a zero opening: the direction from a short segment
    const Eigen::Vector3d a1 = RayOnHorizontalPlane(camera, u - du, v - dv, p_WS.z(), surface_depth_m);
    const Eigen::Vector3d b1 = RayOnHorizontalPlane(camera, u + du, v + dv, p_WS.z(), surface_depth_m);
    command.yaw = std::atan2(b1.y() - a1.y(), b1.x() - a1.x());
  }
  command.width_m = std::clamp((b - a).head<2>().norm(), 0.0, stroke_m);
  return command;
}

PixelGraspPlan PlanPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame, const PixelGrasp& grasp,
                              const PixelGraspConfig& config, const GripperPlanning& planning) {
  PixelGraspPlan plan;
  const double surface = CentreSurfaceDepth(frame, grasp, config.window_px);
  if (surface <= 0.0) {
    plan.problem = "no depth under the detected grasp";
    return plan;
  }
  const Eigen::Vector3d p_WS = BackProjectToWorld(camera, grasp.u, grasp.v, surface);  // the surface seen
  if (!ObjectRegion{}.Contains(p_WS)) {
    plan.problem = "the grasp centre is not where objects stand (on the arm or beyond the table)";
    return plan;
  }
  const GripperConfig& g = planning.gripper;
  GraspCommand command = ImageGraspToCommand(camera, grasp, surface, config, g.stroke_m);
  plan.centre_z_m = p_WS.z();
  command.p_WT.head<2>() = GraspCentre(camera, frame, p_WS, command, config, g);
  const Eigen::Vector2d c = command.p_WT.head<2>();
  const Eigen::Vector2d along(std::cos(command.yaw), std::sin(command.yaw));
  const double opening = DescentOpening(planning.sequence, g.stroke_m, command.width_m);
  const double offset = 0.5 * (opening + g.pad_thickness_m);
  const bool median = MedianFootprints(config);
  plan.between_z_m = HighestSurface(camera, frame, c, along, 0.5 * opening, 0.5 * g.pad_width_m, median);
  for (int side = 0; side < 2; ++side) {
    plan.finger_z_m[side] =
        HighestSurface(camera, frame, c + (side == 0 ? -offset : offset) * along, along,
                       0.5 * g.pad_thickness_m + config.footprint_margin_m, 0.5 * g.pad_width_m + config.footprint_margin_m,
                       median);
  }
  plan.palm_z_m = HighestSurface(camera, frame, c, along, 0.5 * g.palm_size_m.y(), 0.5 * g.palm_size_m.x(), median);
  if (config.grasp_depth == "footprints") {
    const double finger = std::max(plan.finger_z_m[0], plan.finger_z_m[1]);
    command.p_WT.z() = std::max({config.min_tcp_z_m, FingertipFloor(finger, config, g) + g.tip_below_tcp_m,
                                 plan.palm_z_m + config.finger_clearance_m - g.palm_above_tcp_m});
  } else if (config.grasp_depth != "centre") {
    throw std::invalid_argument("grasp_depth must be footprints or centre, got '" + config.grasp_depth + "'");
  }
  plan.candidate = command;
  plan.planned = true;
  if (config.finger_check) plan.problem = FingerProblem(plan, command.p_WT.z(), config, g);
  if (plan.problem.empty()) plan.command = command;
  return plan;
}

PixelGraspPlan ChooseRankedGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                 const std::vector<PixelGrasp>& grasps, const PixelGraspConfig& config,
                                 const GripperPlanning& gripper) {
  if (grasps.empty()) throw std::invalid_argument("ChooseRankedGrasp: no grasps");
  const int tries = config.finger_check ? std::clamp(config.finger_check_top_k, 1, static_cast<int>(grasps.size())) : 1;
  PixelGraspPlan best;
  for (int i = 0; i < tries; ++i) {
    PixelGraspPlan plan = PlanPixelGrasp(camera, frame, grasps[i], config, gripper);
    plan.rank = i;
    if (plan.command) return plan;
    if (i == 0) best = plan;
  }
  if (tries > 1) best.problem += " (and in the next " + std::to_string(tries - 1) + " ranked grasps)";
  return best;
}

}  // namespace nasgrasp
