#pragma once
// What World owns, kept out of world.h so that only sim/ sources include Bullet's headers.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableLagrangianForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "sim/world.h"

namespace nasgrasp {
namespace internal {

// The deformable solver with a settable linear-solver tolerance (protected in Bullet).
class TolerantDeformableSolver : public btDeformableBodySolver {
 public:
  explicit TolerantDeformableSolver(double tolerance) {
    m_cg.setTolerance(static_cast<btScalar>(tolerance));
    m_cr.setTolerance(static_cast<btScalar>(tolerance));
  }
};

}  // namespace internal

struct World::Impl {
  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<internal::TolerantDeformableSolver> deformable_solver;
  std::unique_ptr<btDeformableMultiBodyConstraintSolver> solver;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> rigid_bodies;
  std::vector<const btCollisionObject*> body_objects;  // by BodyId::value - 1
  std::vector<BodyId> rigid_body_ids;  // parallel to rigid_bodies
  std::vector<std::unique_ptr<btMultiBody>> multibodies;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> multibody_constraints;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // by MotorId::value
  std::vector<std::unique_ptr<btSoftBody>> soft_bodies;
  std::vector<BodyId> soft_body_ids;  // parallel to soft_bodies
  std::vector<std::unique_ptr<btDeformableLagrangianForce>> forces;
};

}  // namespace nasgrasp
