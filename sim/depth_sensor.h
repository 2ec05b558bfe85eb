#pragma once
// A depth-sensor model for rendered frames, off by default: depth-dependent Gaussian noise, holes
// along steep edges, randomly invalid pixels, and what transparent surfaces return.

#include <cstdint>
#include <set>

#include "common/field_checks.h"
#include "sim/renderer.h"

namespace nasgrasp {

struct DepthSensorConfig {
  bool enabled = false;
  double sigma_base_m = 0.001;       ///< noise standard deviation at zero range [m]
  double sigma_per_m2 = 0.002;       ///< extra standard deviation per squared metre of depth
  double edge_jump_m = 0.01;         ///< a 4-neighbour this much nearer or farther = steep edge
  double edge_hole_probability = 0.5;  ///< chance that a steep-edge pixel returns nothing
  double invalid_fraction = 0.002;   ///< chance that any pixel returns nothing
  enum class Transparent { kBehind, kHoles };
  Transparent transparent = Transparent::kHoles;  ///< what a transparent surface returns

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled);
    a->Visit("sigma_base_m", &sigma_base_m, AtLeast{0.0});
    a->Visit("sigma_per_m2", &sigma_per_m2, AtLeast{0.0});
    a->Visit("edge_jump_m", &edge_jump_m, Positive{});
    a->Visit("edge_hole_probability", &edge_hole_probability, InRange{0.0, 1.0});
    a->Visit("invalid_fraction", &invalid_fraction, InRange{0.0, 1.0});
    a->VisitEnum("transparent", &transparent, {{Transparent::kHoles, "holes"}, {Transparent::kBehind, "behind"}});
  }
};

/// Applies the model to `frame` in place; draws its randomness from `seed` only. Pixels whose mask
/// id is in `transparent_ids` return holes (kHoles) or keep the depth behind them (kBehind) even
/// when the rest of the model is off.
void ApplyDepthSensor(const DepthSensorConfig& config, std::uint64_t seed,
                      const std::set<int>& transparent_ids, RgbdFrame* frame);

}  // namespace nasgrasp
