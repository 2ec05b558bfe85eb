#pragma once
// Round mesh parts as Bullet primitives. A convex hull of a faceted sphere or cylinder is a poor
// contact geometry: measured on a 48-segment 6 cm sphere mesh gripped at 20 N, the pads sink
// 2.5 mm into its facets and it holds 1.6x what the friction law allows (docs/physics.md). A part
// whose vertices lie on a sphere, or on a cylinder with two flat caps, collides as that exact
// primitive instead; every other part stays a convex hull.

#include <optional>

#include "sim/physics/robot_description.h"
#include "sim/physics/triangle_mesh.h"

namespace nasgrasp {

struct RoundFitConfig {
  double radial_tolerance = 0.02;  ///< vertices within this fraction of the fitted radius
  double volume_tolerance = 0.05;  ///< the part's volume within this fraction of the primitive's
};

/// The sphere or cylinder (axis along X, Y or Z of the mesh frame) that `part` is a faceted
/// version of, as a ShapeDesc in the mesh frame (X_LS places it); nothing when it is neither.
std::optional<ShapeDesc> FitRoundPrimitive(const TriangleMesh& part, const RoundFitConfig& config = {});

}  // namespace nasgrasp
