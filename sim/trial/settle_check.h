#pragma once
// Drops an object on the empty table and reports whether it comes to rest: the check behind
// `nasgrasp objects check` and the catalogue tests.

#include <string>

#include "sim/trial/scene_object.h"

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

struct RollReport {
  double rest_time_s = -1.0;  ///< from release until the centre stayed below the rest speed (-1: never)
  double distance_m = 0.0;    ///< horizontal travel of the centre from release to the end
  std::string problem;        ///< empty when it came to rest
};

/// Places `object` resting on the table at (0.3, 0) and releases it rolling along +X of W at
/// `speed_mps` without slipping (angular velocity speed / `radius_m` about +Y of W); 0 releases it
/// at rest. Simulates `duration_s`; at rest as in CheckSettling.
RollReport RollOnTable(const ObjectSpec& object, double speed_mps, double radius_m, double duration_s,
                       double rest_speed_mps = 0.002, const WorldConfig& world_config = {});

/// Lowest point of a placed object's geometry in W [m].
double LowestPoint(const ObjectSpec& object, const Eigen::Isometry3d& X_WO);

}  // namespace nasgrasp
