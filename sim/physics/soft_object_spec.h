#pragma once
// What a deformable object is made of: its geometry, resolution, material and damage criterion.
// Pure data; sim/physics/world_soft.cc turns it into a Bullet soft body.

#include <Eigen/Core>
#include <string>

namespace nasgrasp {

struct SoftObjectSpec {
  /// kVolume: tetrahedral grid with a Neo-Hookean material (sponge, bubble wrap).
  /// kCloth: a mass-spring sheet lying on the table (tissue, cloth strip, rope-like strip).
  /// kShell: a mass-spring surface: a closed box (plastic box) or an open tube (paper core).
  enum class Model { kVolume, kCloth, kShell };
  enum class Shape { kBox, kTube, kPatch };
  Model model = Model::kVolume;
  Shape shape = Shape::kBox;
  /// kBox: extents x, y, z. kTube: outer diameter, (unused), height (axis along Z).
  /// kPatch: extents x, y (thickness unused) [m].
  Eigen::Vector3d size_m{0.05, 0.08, 0.04};
  /// Grid cells along x, y, z (kTube: segments around, unused, rings along the axis).
  Eigen::Vector3i cells{3, 5, 2};
  double mass_kg = 0.012;
  // kVolume material
  double youngs_modulus_pa = 3e4;
  double poisson_ratio = 0.3;
  double elastic_damping = 0.05;  ///< Neo-Hookean damping coefficient [s]
  // kCloth / kShell material (Bullet mass-spring units: N/m per link)
  double spring_stiffness = 5.0;
  double bending_stiffness = 0.2;
  double spring_damping = 0.002;
  double friction = 1.0;
  double margin_m = 0.002;  ///< collision margin of the surface
  /// Damage criteria (0 = not used; any one crossed = damaged): the largest principal Green
  /// strain of any tetrahedron (or any inverted one), the squeeze between the pads as a fraction
  /// of the width at first contact, and the grip force per pad [N].
  double max_principal_strain = 0.0;
  double max_compression = 0.0;
  double max_grip_force_n = 0.0;
  /// Internal physics steps per 1/240 s step this body needs to stay stable (explicit
  /// integration: stiffer and lighter bodies need more).
  int substeps = 16;
  Eigen::Vector4f rgba{0.95f, 0.85f, 0.30f, 1.0f};
};

}  // namespace nasgrasp
