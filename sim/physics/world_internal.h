#pragma once
// What World owns, kept out of world.h so that only sim/ sources include Bullet's headers.

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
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

#include "sim/physics/world.h"
#include "sim/physics/world_solver.h"
#include "sim/physics/world_table_contact.h"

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

// The user index 2 of a collision object whose contacts have no rolling resistance (a robot
// link when WorldConfig::robot_rolling_friction is off).
constexpr int kNoRollingContact = 1;

// Installs, once per process, Bullet's rule for a pair's rolling friction with one exception: a
// pair with a kNoRollingContact object has none.
void InstallRollingFrictionRule();

// Hull-hull pairs (objects touching objects) without the separating-axis test, whatever the
// dispatch info says (WorldConfig::object_pairs_separating_axis_test).
class HullPairAlgorithm : public btConvexConvexAlgorithm {
 public:
  using btConvexConvexAlgorithm::btConvexConvexAlgorithm;
  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    btDispatcherInfo without_test = info;
    without_test.m_enableSatConvex = false;
    btConvexConvexAlgorithm::processCollision(a, b, without_test, result);
  }
  struct CreateFunc : public btConvexConvexAlgorithm::CreateFunc {
    using btConvexConvexAlgorithm::CreateFunc::CreateFunc;
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* a,
                                                   const btCollisionObjectWrapper* b) override {
      void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullPairAlgorithm));
      return new (memory) HullPairAlgorithm(ci.m_manifold, ci, a, b, m_pdSolver, m_numPerturbationIterations,
                                            m_minimumPointsPerturbationThreshold);
    }
  };
};

}  // namespace internal

struct World::Impl {
  std::unique_ptr<btSoftBodyRigidBodyCollisionConfiguration> collision_config;
  std::unique_ptr<btGjkEpaPenetrationDepthSolver> hull_pair_depth_solver;
  std::unique_ptr<internal::HullPairAlgorithm::CreateFunc> hull_pair_algorithm;
  std::unique_ptr<internal::TableContactAlgorithm::CreateFunc> table_contact_algorithm;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<internal::TolerantDeformableSolver> deformable_solver;
  std::unique_ptr<internal::ContactSpeedSolver> solver;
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
  std::vector<std::vector<btDeformableLagrangianForce*>> soft_body_forces;  // parallel too
  std::vector<bool> soft_body_parked;                                       // parallel too
  std::vector<std::unique_ptr<btDeformableLagrangianForce>> forces;
};

}  // namespace nasgrasp
