#pragma once
// Rigid objects made of triangle-mesh parts (each part convex, or made convex by its hull): the
// catalogue's household objects and user meshes.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/physics/triangle_mesh.h"
#include "sim/physics/world.h"

namespace nasgrasp {

struct RigidObjectSpec {
  std::string name = "object";
  std::string source;  ///< the mesh file, for messages
  /// Parts in the object frame O [m]: Z up, the object standing on z = min z.
  std::vector<std::shared_ptr<const TriangleMesh>> parts;
  double mass_kg = 0.1;
  /// A user mesh's surface: the catalogue's defaults (objects/catalogue.h), with rolling and
  /// spinning resistance so a round mesh comes to rest (docs/physics.md).
  ContactMaterial material{0.7, 0.001, 0.0005, 0.0};
  Eigen::Vector4f rgba{0.8f, 0.5f, 0.2f, 1.0f};
  bool transparent = false;
  /// A part that is a faceted sphere or cylinder collides (and is drawn) as that primitive
  /// (sim/physics/round_fit.h); false keeps every part a convex hull.
  bool fit_round_parts = true;
};

/// Reads `path` (OBJ/STL/PLY through assimp), scales it (uniform), and validates it with
/// ValidateRigidObject for a gripper of `stroke_m` (GripperConfig::stroke_m).
/// @throws std::runtime_error naming the file and the problem.
RigidObjectSpec LoadRigidObject(const std::string& path, double scale, double mass_kg, double stroke_m);

/// Rejects empty meshes, meshes with no volume, non-positive mass, and objects of which no part
/// fits between the open fingers: every part's narrowest horizontal width exceeds
/// `max_opening_m` (for a one-part mesh: its footprint), so no top-down grasp can hold them.
/// @throws std::runtime_error naming spec.source and what is wrong.
void ValidateRigidObject(const RigidObjectSpec& spec, double max_opening_m);

/// The narrowest width [m] of the object's footprint on the table over all horizontal directions.
double NarrowestHorizontalWidth(const RigidObjectSpec& spec);
/// The same for its narrowest part (a hammer's handle).
double NarrowestPartWidth(const RigidObjectSpec& spec);

/// Rigid body placed resting on the table at (x, y) turned by yaw.
struct PlacedRigidObject {
  BodyId body_id;
  Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();  ///< object frame in the body frame
};

/// Adds the object with its true centre of mass and inertia (from the mesh volume).
PlacedRigidObject SpawnRigidObject(World* world, const RigidObjectSpec& spec, double x, double y,
                                   double yaw);

}  // namespace nasgrasp
