#pragma once
// Dense grasp candidates for a dataset scene, as Jacquard draws them: antipodal pairs found on the
// noise-free depth first, then random grasps over the objects' pixels x closing angles x openings
// (and, with hull_fraction, over the pixels inside an object's outline that are not on it),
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
  /// Of the random candidates, this share is centred inside an object's convex outline but off
  /// the object (a ring's hole, the gap of a mug's handle), aimed at that object. Object-pixel
  /// centres never draw a grasp across a hole wider than 2 x target_search_px: in sim_v10's 344
  /// single-ring scenes none of 104,033 candidates did (docs/retraining.md). 0: off, as sim_v10.
  double hull_fraction = 0.0;
};

/// Pixels (v * width + u) inside the convex outline of the pixels whose mask is `id` and on no
/// object of `ids` (the hole of a ring, a handle's gap, a C's inside).
std::vector<int> OutlinePixelsOffObjects(const RgbdFrame& frame, BodyId id, const std::vector<BodyId>& ids);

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
