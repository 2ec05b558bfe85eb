#pragma once
// Whatever a trial puts on the table: a primitive, a rigid mesh object or a soft body,
// behind one interface for placing it, grasping it and rendering it.

#include <functional>
#include <optional>
#include <string>

#include "sim/robot/grasp_executor.h"
#include "sim/physics/primitive_object.h"
#include "sim/render/render_look.h"
#include "sim/physics/rigid_object.h"
#include "sim/physics/soft_object_spec.h"
#include "sim/physics/world.h"

namespace nasgrasp {

struct Appearance;  // sim/render/renderer.h

/// A good top-down grasp in the object frame O (hand-picked, from the catalogue).
struct ObjectGraspHint {
  Eigen::Vector3d p_OT = Eigen::Vector3d::Zero();  ///< TCP in O [m]
  double yaw = 0.0;                                ///< closing direction from X of O [rad]
};

struct ObjectSpec {
  std::string name;
  std::string category;  ///< primitive, target, distractor, deformable, unseen, user
  std::optional<PrimitiveObjectSpec> primitive;
  std::optional<RigidObjectSpec> rigid;
  std::optional<SoftObjectSpec> soft;
  std::optional<ObjectGraspHint> grasp_hint;
  std::optional<Material> material;  ///< its look when an experiment turns textures on
};

/// An object placed in a world.
struct PlacedObject {
  std::vector<BodyId> body_ids;
  bool transparent = false;  ///< drawn as glass (see Appearance)
  GraspTarget target;                       ///< bodies and reference point for the executor
  std::function<Eigen::Isometry3d()> X_WO;  ///< the object frame now
};

/// The primitive as a rigid mesh object of the same size, mass and surface (its
/// PrimitiveSurfaceMesh, standing on z = 0 of O), named "<shape> mesh".
ObjectSpec MeshTwinOfPrimitive(const std::string& shape_name, int segments = 48);

/// The world settings a trial with `spec` needs: soft bodies raise the internal sub-steps.
WorldConfig WorldConfigFor(const ObjectSpec& spec, WorldConfig base);

/// Adds `spec` resting on the table at (x, y) turned by yaw [m, m, rad].
/// @throws std::invalid_argument when the spec holds no object.
PlacedObject PlaceObject(World* world, const ObjectSpec& spec, double x, double y, double yaw);

/// With look.textures: `placed`'s bodies drawn with spec's material (plain without one) and the
/// table with look.table. With the look's object_* drift: `placed`'s bodies recoloured and given
/// the print and gloss (DriftObjectSurface). Nothing otherwise.
void AddLookMaterials(const LookConfig& look, const World& world, const PlacedObject& placed, const ObjectSpec& spec,
                      Appearance* appearance);

/// The catalogue's hand-picked grasp for an object standing at X_WO, as a command in W.
GraspCommand HintedGrasp(const ObjectGraspHint& hint, const Eigen::Isometry3d& X_WO, double stroke_m);

}  // namespace nasgrasp
