#pragma once
// Volume, centre of mass and inertia of closed triangle meshes (divergence theorem).

#include <Eigen/Core>
#include <vector>

#include "sim/physics/triangle_mesh.h"

namespace nasgrasp {

struct MassProperties {
  double volume_m3 = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();              ///< in the mesh frame [m]
  Eigen::Matrix3d inertia_per_kg = Eigen::Matrix3d::Zero();   ///< about com, for 1 kg [m^2]
};

/// Mass properties of the union of `parts` (each closed; orientation may be inward or outward).
/// A part with no volume contributes nothing; the caller decides what zero volume means.
MassProperties ComputeMassProperties(const std::vector<TriangleMesh>& parts);

}  // namespace nasgrasp
