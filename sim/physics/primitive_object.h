#pragma once
// Primitive test objects (box, cylinder, sphere) placed resting on the table.

#include <Eigen/Core>
#include <string>

#include "sim/physics/triangle_mesh.h"
#include "sim/physics/world.h"

namespace nasgrasp {

struct PrimitiveObjectSpec {
  enum class Shape { kBox, kCylinder, kSphere };
  Shape shape = Shape::kBox;
  /// Box: extents x, y, z. Cylinder: diameter, diameter, height (axis along Z). Sphere: diameter.
  Eigen::Vector3d size_m{0.05, 0.05, 0.05};
  double mass_kg = 0.1;
  double friction = 0.8;
  double spinning_friction = 0.001;  ///< [m]
  double rolling_friction = 0.0005;  ///< [m], keeps a sphere from rolling forever
  Eigen::Vector4f rgba{0.85f, 0.20f, 0.20f, 1.0f};
};

/// The defaults for "box" (5 cm cube, 0.1 kg), "cylinder" (6 cm x 10 cm, 0.15 kg) and "sphere"
/// (6 cm, 0.08 kg). @throws std::invalid_argument listing the valid names.
PrimitiveObjectSpec DefaultPrimitive(const std::string& name);

/// Sets the size from "S" (every dimension, or diameter) or "A,B" (cylinder: diameter, height) or
/// "X,Y,Z" (box). @throws std::invalid_argument for a malformed or non-positive size.
void ApplySizeFlag(const std::string& text, PrimitiveObjectSpec* spec);

/// Height of the centre above the table when the object rests on it [m].
double RestHeight(const PrimitiveObjectSpec& spec);

/// The primitive's surface as triangles, centred like the primitive (its centre at the origin,
/// Z up): a box's 12 triangles, a `segments`-sided prism for a cylinder, a UV sphere of
/// `segments` meridians and `segments` / 2 bands. The mesh twin of a primitive, so mesh and
/// primitive physics can be compared on the same size.
TriangleMesh PrimitiveSurfaceMesh(const PrimitiveObjectSpec& spec, int segments = 48);

/// Adds the object resting on the table at (x, y) [m] turned by yaw [rad] about Z.
/// Returns its body id (named "object").
BodyId SpawnPrimitive(World* world, const PrimitiveObjectSpec& spec, double x, double y, double yaw,
                   const std::string& name = "object");

}  // namespace nasgrasp
