#pragma once
// Drops an object on the empty table and reports whether it comes to rest: the check behind
// `nasgrasp objects check` and the catalogue tests.

#include <string>

#include "sim/scene_object.h"

namespace nasgrasp {

struct SettleReport {
  bool settled = false;          ///< at rest within the time, not sunk, not unstable
  double settle_time_s = -1.0;   ///< first time from which it stayed below the rest speed
  double final_speed_mps = 0.0;  ///< centre speed at the end, over the last 0.1 s
  double sink_m = 0.0;           ///< how far its lowest point is below the table top at the end
  double max_sink_m = 0.0;       ///< the same, worst moment (impact)
  std::string problem;           ///< empty when settled
};

/// Places `object` `drop_height_m` above its resting pose and simulates `duration_s`.
/// At rest = the centre moves slower than `rest_speed_mps` (measured as displacement over 0.1 s,
/// which the solver's contact corrections do not inflate) from then to the end.
SettleReport CheckSettling(const ObjectSpec& object, double drop_height_m = 0.02,
                           double duration_s = 2.0, double rest_speed_mps = 0.005,
                           double max_sink_m = 0.002);

/// Lowest point of a placed object's geometry in W [m].
double LowestPoint(const ObjectSpec& object, const Eigen::Isometry3d& X_WO);

}  // namespace nasgrasp
