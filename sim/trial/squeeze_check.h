#pragma once
// Squeezes a soft object between the gripper's pads and lets go: the deformation under a given
// grip force, how far it springs back, and whether its damage threshold was crossed. The check
// behind `nasgrasp objects check` for deformables and the catalogue tests.

#include <string>

#include "sim/trial/scene_object.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {

struct SqueezeReport {
  double force_limit_n = 0.0;     ///< the gripper's force limit per pad
  double rest_width_m = 0.0;      ///< extent along the closing direction before the grasp
  double squeezed_width_m = 0.0;  ///< between the pads at the end of the hold (less the margins)
  double peak_grip_force_n = 0.0;
  double compression = 0.0;       ///< 1 - squeezed / rest width
  /// Shape after the pads opened again: the largest relative edge-length change of the body
  /// (0 = back to its rest shape), at rest before the grasp and after the release.
  double rest_stretch = 0.0;
  double residual_stretch = 0.0;
  bool damaged = false;
  int steps = 0;                  ///< time steps simulated (settle, grasp, release)
  std::string outcome;            ///< the grasp's reason: none, damaged, missed, ...
  std::string detail;
};

/// Grasps `object` (a soft one, with a grasp hint) at (0.5, 0) with the gripper's force limit
/// at `force_limit_n`, lifts it 5 mm and holds it 0.3 s, then opens the pads and waits
/// `release_time_s`. @throws std::invalid_argument when the object is not soft.
SqueezeReport SqueezeSoftObject(const ObjectSpec& object, double force_limit_n,
                                double release_time_s = 1.0, TrialConfig config = {});

/// Compresses a soft object standing on the table under a rigid plate of `plate_mass_kg` that
/// covers its whole top, set onto it at rest: how far the plate goes down [m], averaged over the
/// second half of `duration_s`. The known-answer stiffness check: at small strain the force m g
/// over it is E A / L.
/// @throws std::invalid_argument when the object is not soft, std::runtime_error when the
/// simulation goes unstable.
double CompressionUnderPlate(const ObjectSpec& object, double plate_mass_kg, double duration_s = 3.0);

}  // namespace nasgrasp
