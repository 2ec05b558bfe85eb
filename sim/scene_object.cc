#include "sim/scene_object.h"

#include <cmath>
#include <stdexcept>

namespace nasgrasp {

PlacedObject PlaceObject(World* world, const ObjectSpec& spec, double x, double y, double yaw) {
  PlacedObject placed;
  int id = 0;
  Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();
  if (spec.primitive) {
    id = SpawnPrimitive(world, *spec.primitive, x, y, yaw, spec.name.empty() ? "object" : spec.name);
    // A primitive's frame is its centre; O stands on the table below it.
    X_BO.translation().z() = -RestHeight(*spec.primitive);
  } else if (spec.rigid) {
    const PlacedRigidObject rigid = SpawnRigidObject(world, *spec.rigid, x, y, yaw);
    id = rigid.body_id;
    X_BO = rigid.X_BO;
  } else {
    throw std::invalid_argument("object '" + spec.name + "' has no shape");
  }
  placed.body_ids = {id};
  placed.target.colliders = {world->RigidBodyCollisionObject(id)};
  placed.target.p_WO = [world, id]() -> Eigen::Vector3d {
    return world->RigidBodyPose(id).translation();
  };
  placed.X_WO = [world, id, X_BO]() -> Eigen::Isometry3d { return world->RigidBodyPose(id) * X_BO; };
  return placed;
}

GraspCommand HintedGrasp(const ObjectGraspHint& hint, const Eigen::Isometry3d& X_WO) {
  GraspCommand command;
  command.p_WT = X_WO * hint.p_OT;
  const Eigen::Vector3d x_O = X_WO.linear().col(0);
  command.yaw = std::atan2(x_O.y(), x_O.x()) + hint.yaw;
  command.width_m = 0.085;
  return command;
}

}  // namespace nasgrasp
