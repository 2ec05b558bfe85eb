#include "sim/trial/scene_object.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/text_format.h"
#include "sim/render/renderer.h"

namespace nasgrasp {

namespace {

// The colour a body is drawn with when nothing overrides it (Renderer::Gl::DrawBodies): its first
// visual's. Every placed object has one (a soft body's carries its colour).
Eigen::Vector4f BodyColour(const World& world, BodyId id) {
  const BodyInfo* body = world.FindBody(id);
  if (body == nullptr || body->visuals.empty()) throw std::logic_error("AddLookMaterials: an object body without a visual");
  return body->visuals[0].rgba;
}

// The damage criteria of a soft object, checked every step after the pads close.
std::function<std::optional<std::string>(const GripState&)> SoftDamageCheck(
    World* world, BodyId id, const SoftObjectSpec& soft) {
  return [world, id, soft](const GripState& grip) -> std::optional<std::string> {
    if (soft.max_grip_force_n > 0 && grip.grip_force_n > soft.max_grip_force_n) {
      return "grip force " + FormatFixed(grip.grip_force_n, 1) + " N exceeds the object's limit of " +
             FormatFixed(soft.max_grip_force_n, 1) + " N";
    }
    if (soft.max_compression > 0 && grip.contact_opening_m > 0) {
      // The pads touch the surface one collision margin away from it.
      const double gap = 2.0 * soft.margin_m;
      const double squeeze = 1.0 - (grip.opening_m - gap) / (grip.contact_opening_m - gap);
      if (squeeze > soft.max_compression) {
        return "squeezed by " + FormatFixed(100 * squeeze, 0) + "% of its width (limit " +
               FormatFixed(100 * soft.max_compression, 0) + "%)";
      }
    }
    if (soft.max_principal_strain > 0) {
      bool inverted = false;
      const double strain = world->SoftBodyMaxStrain(id, &inverted);
      if (inverted) return std::string("a tetrahedron of the material turned inside out");
      if (strain > soft.max_principal_strain) {
        return "material strain " + FormatFixed(strain, 2) + " exceeds its limit of " +
               FormatFixed(soft.max_principal_strain, 2);
      }
    }
    return std::nullopt;
  };
}

PlacedObject PlaceSoftObject(World* world, const ObjectSpec& spec, double x, double y, double yaw) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(x, y, spec.soft->margin_m);
  const BodyId id = world->AddSoftObject(spec.name.empty() ? "object" : spec.name, *spec.soft, X_WO);
  PlacedObject placed;
  placed.body_ids = {id};
  placed.target.bodies = {id};
  placed.target.p_WO = [world, id]() -> Eigen::Vector3d { return world->SoftBodyCentroid(id); };
  placed.target.soft_touches = [world, id](BodyId other) {
    return world->SoftBodyTouches(id, other);
  };
  placed.target.damage_check = SoftDamageCheck(world, id, *spec.soft);
  placed.target.park = [world, id](double rest_speed_mps) {
    return world->ParkSoftBody(id, rest_speed_mps);
  };
  placed.target.unpark = [world, id]() { world->UnparkSoftBody(id); };
  placed.target.bounds = [world, id](Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
    world->SoftBodyBounds(id, lo, hi);
  };
  // A soft body has no orientation of its own: O keeps the placement yaw, follows the node
  // centroid in x and y and stands at the lowest node.
  const Eigen::Matrix3d R_WO = X_WO.linear();
  placed.X_WO = [world, id, R_WO]() -> Eigen::Isometry3d {
    Eigen::Vector3d lo, hi;
    world->SoftBodyBounds(id, &lo, &hi);
    const Eigen::Vector3d c = world->SoftBodyCentroid(id);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_WO;
    X.translation() = Eigen::Vector3d(c.x(), c.y(), lo.z());
    return X;
  };
  return placed;
}

}  // namespace

ObjectSpec MeshTwinOfPrimitive(const std::string& shape_name, int segments) {
  const PrimitiveObjectSpec primitive = DefaultPrimitive(shape_name);
  TriangleMesh mesh = PrimitiveSurfaceMesh(primitive, segments);
  for (auto& v : mesh.vertices) v.z() += static_cast<float>(RestHeight(primitive));
  RigidObjectSpec rigid;
  rigid.name = shape_name + " mesh";
  rigid.source = rigid.name + " (generated)";
  rigid.parts = {std::make_shared<const TriangleMesh>(std::move(mesh))};
  rigid.mass_kg = primitive.mass_kg;
  rigid.material.friction = primitive.friction;
  rigid.material.spinning_friction = primitive.spinning_friction;
  rigid.material.rolling_friction = primitive.rolling_friction;
  rigid.rgba = primitive.rgba;
  ObjectSpec spec;
  spec.name = rigid.name;
  spec.category = "primitive";
  spec.rigid = std::move(rigid);
  return spec;
}

WorldConfig WorldConfigFor(const ObjectSpec& spec, WorldConfig base) {
  if (spec.soft) base.substeps = std::max(base.substeps, spec.soft->substeps);
  return base;
}

void AddLookMaterials(const LookConfig& look, const World& world, const PlacedObject& placed, const ObjectSpec& spec,
                      Appearance* appearance) {
  if (!look.textures && !look.DriftsObjects()) return;
  if (look.textures) appearance->materials[world.table()] = look.table;
  for (const BodyId id : placed.body_ids) {
    Material material = look.textures ? spec.material.value_or(Material{}) : Material{};
    if (look.DriftsObjects()) {
      Eigen::Vector4f rgba = BodyColour(world, id);
      DriftObjectSurface(look, &rgba, &material);
      appearance->colors[id] = rgba;
    }
    // A plain material shades as the plain program does; leaving it out keeps the cheaper one.
    if (look.textures || material.pattern != Material::Pattern::kPlain || material.specular > 0.0) {
      appearance->materials[id] = material;
    }
  }
}

PlacedObject PlaceObject(World* world, const ObjectSpec& spec, double x, double y, double yaw) {
  if (spec.soft) return PlaceSoftObject(world, spec, x, y, yaw);
  PlacedObject placed;
  BodyId id;
  Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();
  if (spec.primitive) {
    id = SpawnPrimitive(world, *spec.primitive, x, y, yaw, spec.name.empty() ? "object" : spec.name);
    // A primitive's frame is its centre; O stands on the table below it.
    X_BO.translation().z() = -RestHeight(*spec.primitive);
  } else if (spec.rigid) {
    const PlacedRigidObject rigid = SpawnRigidObject(world, *spec.rigid, x, y, yaw);
    id = rigid.body_id;
    placed.transparent = spec.rigid->transparent;
    X_BO = rigid.X_BO;
  } else {
    throw std::invalid_argument("object '" + spec.name + "' has no shape");
  }
  placed.body_ids = {id};
  placed.target.bodies = {id};
  placed.target.p_WO = [world, id]() -> Eigen::Vector3d {
    return world->RigidBodyPose(id).translation();
  };
  placed.X_WO = [world, id, X_BO]() -> Eigen::Isometry3d { return world->RigidBodyPose(id) * X_BO; };
  return placed;
}

GraspCommand HintedGrasp(const ObjectGraspHint& hint, const Eigen::Isometry3d& X_WO, double stroke_m) {
  GraspCommand command;
  command.p_WT = X_WO * hint.p_OT;
  const Eigen::Vector3d x_O = X_WO.linear().col(0);
  command.yaw = std::atan2(x_O.y(), x_O.x()) + hint.yaw;
  command.width_m = stroke_m;
  return command;
}

}  // namespace nasgrasp
