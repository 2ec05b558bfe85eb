#include "runner/pixel_grasp_command.h"

#include <algorithm>
#include <cmath>

namespace nasgrasp {

GraspCommand ImageGraspToCommand(const CameraConfig& camera, const PixelGrasp& grasp, double surface_depth_m,
                                 const PixelGraspConfig& config, double stroke_m) {
  const auto& k = camera.intrinsics;
  const double u = grasp.u, v = grasp.v;
  GraspCommand command;
  command.p_WT = BackProjectToWorld(camera, u, v, surface_depth_m) - Eigen::Vector3d(0, 0, config.descend_m);
  command.p_WT.z() = std::max(command.p_WT.z(), config.min_tcp_z_m);
  // The closing line in the image (v grows downwards), projected onto the table plane.
  const double du = std::cos(grasp.angle_rad), dv = -std::sin(grasp.angle_rad);
  const Eigen::Vector3d a = BackProjectToWorld(camera, u - 10 * du, v - 10 * dv, surface_depth_m);
  const Eigen::Vector3d b = BackProjectToWorld(camera, u + 10 * du, v + 10 * dv, surface_depth_m);
  command.yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  command.width_m = std::clamp(grasp.opening_px * surface_depth_m / (0.5 * (k.fx + k.fy)), 0.0, stroke_m);
  return command;
}

std::optional<GraspCommand> CommandFromPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                                  const PixelGrasp& grasp, const PixelGraspConfig& config,
                                                  double stroke_m) {
  const int u0 = static_cast<int>(std::lround(grasp.u)), v0 = static_cast<int>(std::lround(grasp.v));
  double surface = 0.0;
  for (int v = v0 - config.window_px; v <= v0 + config.window_px; ++v) {
    for (int u = u0 - config.window_px; u <= u0 + config.window_px; ++u) {
      if (u < 0 || v < 0 || u >= frame.width || v >= frame.height) continue;
      const double d = frame.depth_at(u, v);
      if (d > 0 && std::isfinite(d) && (surface == 0.0 || d < surface)) surface = d;
    }
  }
  if (surface <= 0.0) return std::nullopt;
  return ImageGraspToCommand(camera, grasp, surface, config, stroke_m);
}

}  // namespace nasgrasp
