#include "sim/physics/world_table_contact.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace nasgrasp {
namespace internal {
namespace {

bool IsTable(const btCollisionObjectWrapper* w) { return w->getCollisionObject()->getUserIndex3() == kTableTop; }

const btConvexPolyhedron* Polyhedron(const btCollisionObjectWrapper* w) {
  return static_cast<const btPolyhedralConvexShape*>(w->getCollisionShape())->getConvexPolyhedron();
}

// Whether `other` is a rigid body whose bounding box lies over the table's top face, its centre
// above it: then no axis separates the two but the top face's normal, and it is the one the
// separating-axis test would pick. World builds the table axis-aligned.
bool OverTopFace(const btCollisionObjectWrapper* table, const btCollisionObjectWrapper* other) {
  if (!btRigidBody::upcast(other->getCollisionObject())) return false;
  const btTransform& X_WT = table->getWorldTransform();
  if (!(X_WT.getBasis() == btMatrix3x3::getIdentity())) return false;
  const btVector3 half = static_cast<const btBoxShape*>(table->getCollisionShape())->getHalfExtentsWithMargin();
  const btVector3& c = X_WT.getOrigin();
  btVector3 lo, hi;
  other->getCollisionShape()->getAabb(other->getWorldTransform(), lo, hi);
  return lo.x() >= c.x() - half.x() && hi.x() <= c.x() + half.x() && lo.y() >= c.y() - half.y() &&
         hi.y() <= c.y() + half.y() && 0.5f * (lo.z() + hi.z()) > c.z() + half.z();
}

}  // namespace

TableContactAlgorithm::TableContactAlgorithm(btPersistentManifold* manifold,
                                             const btCollisionAlgorithmConstructionInfo& ci,
                                             const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                                             btConvexPenetrationDepthSolver* depth_solver, int perturbations,
                                             int perturbation_threshold)
    : btConvexConvexAlgorithm(manifold, ci, a, b, depth_solver, perturbations, perturbation_threshold),
      owns_manifold_(manifold == nullptr) {}

void TableContactAlgorithm::processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                                             const btDispatcherInfo& info, btManifoldResult* result) {
  const bool table_is_a = IsTable(a);
  const btCollisionObjectWrapper* table = table_is_a ? a : b;
  const btCollisionObjectWrapper* other = table_is_a ? b : a;
  const btConvexPolyhedron* hull_a = Polyhedron(a);
  const btConvexPolyhedron* hull_b = Polyhedron(b);
  // The first call (Bullet's path makes the manifold) and every body not over the top face.
  if (!getManifold() || !info.m_enableSatConvex || !hull_a || !hull_b || !OverTopFace(table, other)) {
    btConvexConvexAlgorithm::processCollision(a, b, info, result);
    return;
  }
  auto* manifold = const_cast<btPersistentManifold*>(getManifold());
  result->setPersistentManifold(manifold);
  // The test's axis: the top face's normal, pointing from b towards a.
  const btVector3 up = table->getWorldTransform().getBasis().getColumn(2);
  const btVector3 sep = table_is_a ? -up : up;
  btScalar min_a, max_a, min_b, max_b;
  btVector3 witness_min, witness_max;
  hull_a->project(a->getWorldTransform(), sep, min_a, max_a, witness_min, witness_max);
  hull_b->project(b->getWorldTransform(), sep, min_b, max_b, witness_min, witness_max);
  if (!(max_a < min_b || max_b < min_a)) {  // touching or overlapping along it: clip
    const btScalar threshold = manifold->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    clip_in_.resize(0);
    btPolyhedralContactClipping::clipHullAgainstHull(sep, *hull_a, *hull_b, a->getWorldTransform(),
                                                     b->getWorldTransform(), btScalar(-1e30f) - threshold,
                                                     threshold, clip_in_, clip_out_, *result);
  }
  if (owns_manifold_) result->refreshContactPoints();
}

btCollisionAlgorithm* TableContactAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b) {
  if (!IsTable(a) && !IsTable(b)) return bullet->CreateCollisionAlgorithm(ci, a, b);
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(TableContactAlgorithm));
  return new (memory) TableContactAlgorithm(ci.m_manifold, ci, a, b, bullet->m_pdSolver,
                                            bullet->m_numPerturbationIterations,
                                            bullet->m_minimumPointsPerturbationThreshold);
}

}  // namespace internal
}  // namespace nasgrasp
