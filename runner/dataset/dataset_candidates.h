#pragma once
// Dense grasp candidates for a dataset scene, as Jacquard draws them: antipodal pairs found on the
// noise-free depth first, then random grasps over the objects' pixels x closing angles x openings,
// each planned into a top-down command with the trials' grasp depth and finger check
// (runner/trials/pixel_grasp_command.h), until enough of them plan to a command.

#include <cstdint>
#include <vector>

#include "runner/trials/pixel_grasp_command.h"

namespace nasgrasp {

struct CandidateConfig {
  int planned = 150;          ///< physics-tested candidates per scene: those that plan to a command
  int max_draws = 450;        ///< stop drawing after this many, planned or not
  int antipodal = 60;         ///< antipodal pairs first, at most this many
  int antipodal_min_distance_px = 4;
  /// Random candidates' openings, as fractions of the stroke seen at the object's depth.
  std::vector<double> opening_fractions{0.5, 0.7, 0.9};
  /// A centre on no object is assigned to the nearest object pixel within this distance [px].
  int target_search_px = 8;
};

struct DenseCandidate {
  PixelGrasp grasp;
  int target = -1;       ///< index of the object it is aimed at (-1: none near its centre)
  PixelGraspPlan plan;   ///< plan.command empty: not executed (plan.problem says why)
};

/// The candidates of one scene (deterministic in `seed`): every one drawn, in order.
/// `object_ids`: the mask value of each of the scene's objects.
std::vector<DenseCandidate> DrawDenseCandidates(const CandidateConfig& config, const PixelGraspConfig& pixel_grasp,
                                           const GripperPlanning& planning, const CameraConfig& camera,
                                           const RgbdFrame& frame, const std::vector<BodyId>& object_ids,
                                           std::uint64_t seed);

}  // namespace nasgrasp
