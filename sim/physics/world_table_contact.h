#pragma once
// Contacts between the table and a hull resting on it, with the table's top normal given
// instead of searched (WorldConfig::table_contact_known_normal; docs/physics.md, setting 15).
// Bullet's separating-axis test tries every face normal of both shapes and every pair of their
// edges, projecting both shapes on each: for a mesh object on the table that was about a fifth
// of the dataset labeller's time, and for a body over the table's top face it always returns
// that face's normal. This algorithm clips with that normal directly, through the same
// btPolyhedralContactClipping::clipHullAgainstHull call and with the same depth limits as the
// test's path in btConvexConvexAlgorithm; a hull that is not over the top face, or not a rigid
// body, goes through Bullet's test as before.

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>

namespace nasgrasp {
namespace internal {

// The user index 3 of the table's collision object.
constexpr int kTableTop = 1;

class TableContactAlgorithm : public btConvexConvexAlgorithm {
 public:
  TableContactAlgorithm(btPersistentManifold* manifold, const btCollisionAlgorithmConstructionInfo& ci,
                        const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                        btConvexPenetrationDepthSolver* depth_solver, int perturbations, int perturbation_threshold);
  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                        const btDispatcherInfo& info, btManifoldResult* result) override;

  /// Box-hull pairs: this algorithm where one of the two is the table, else Bullet's own
  /// (`bullet`, the collision configuration's convex-convex function, whose depth solver and
  /// multipoint settings this one shares).
  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    explicit CreateFunc(btConvexConvexAlgorithm::CreateFunc* bullet) : bullet(bullet) {}
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* a,
                                                   const btCollisionObjectWrapper* b) override;
    btConvexConvexAlgorithm::CreateFunc* bullet;
  };

 private:
  bool owns_manifold_;
  btVertexArray clip_in_, clip_out_;
};

}  // namespace internal
}  // namespace nasgrasp
