#include "runner/pixel_grasp_command.h"

#include <algorithm>
#include <cmath>

namespace nasgrasp {

std::optional<GraspCommand> CommandFromPixelGrasp(const CameraConfig& camera, const RgbdFrame& frame,
                                                  const PixelGrasp& grasp, const PixelGraspConfig& config) {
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
  const TopDownGrasp g = ImageGraspToTopDown(camera, grasp.u, grasp.v, grasp.angle_rad, grasp.opening_px, surface,
                                             config.descend_m, config.min_tcp_z_m);
  GraspCommand command;
  command.p_WT = g.p_WT;
  command.yaw = g.yaw;
  command.width_m = std::clamp(g.width_m, 0.0, 0.085);
  return command;
}

double MedianDepth(const RgbdFrame& frame) {
  std::vector<float> valid;
  valid.reserve(frame.depth.size());
  for (float d : frame.depth) {
    if (d > 0 && std::isfinite(d)) valid.push_back(d);
  }
  if (valid.empty()) return 0.0;
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  return valid[valid.size() / 2];
}

}  // namespace nasgrasp
