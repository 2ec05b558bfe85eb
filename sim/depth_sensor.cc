#include "sim/depth_sensor.h"

#include <cmath>
#include <random>
#include <vector>

namespace nasgrasp {

void ApplyDepthSensor(const DepthSensorConfig& config, std::uint64_t seed,
                      const std::set<int>& transparent_ids, RgbdFrame* frame) {
  const int w = frame->width, h = frame->height;
  std::vector<float>& depth = frame->depth;
  if (config.transparent == DepthSensorConfig::Transparent::kHoles && !transparent_ids.empty()) {
    for (std::size_t i = 0; i < depth.size(); ++i) {
      if (transparent_ids.count(frame->mask[i])) depth[i] = 0.0f;
    }
  }
  if (!config.enabled) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::vector<float> clean = depth;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float z = clean[i];
      // Draw every random number for every pixel so the stream does not depend on the scene.
      const double noise = gauss(rng);
      const double edge_draw = uniform(rng);
      const double invalid_draw = uniform(rng);
      if (z <= 0.0f) continue;
      bool edge = false;
      const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const float zn = clean[static_cast<std::size_t>(vv) * w + uu];
        if (zn <= 0.0f || std::abs(zn - z) > config.edge_jump_m) edge = true;
      }
      if ((edge && edge_draw < config.edge_hole_probability) ||
          invalid_draw < config.invalid_fraction) {
        depth[i] = 0.0f;
        continue;
      }
      const double sigma = config.sigma_base_m + config.sigma_per_m2 * z * z;
      depth[i] = static_cast<float>(z + sigma * noise);
    }
  }
}

}  // namespace nasgrasp
