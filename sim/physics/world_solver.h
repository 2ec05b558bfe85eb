#pragma once
// The world's constraint solver: Bullet's deformable multibody solver with a settable rule for
// when a step's iterations have converged (WorldConfig::angular_residual_lever_m).

#include <BulletDynamics/ConstraintSolver/btSolverBody.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>

#include <vector>

namespace nasgrasp {
namespace internal {

// Bullet stops a step's iterations once every row's last change of velocity, squared, is below
// the residual threshold. A linear row's change is a speed [m/s]; a rolling or spinning friction
// row's is an angular speed [rad/s], and on a light object, whose inertia is tiny, those rows
// keep it above the threshold long after the contact forces have settled. With a lever > 0 the
// rolling and spinning rows of a robot link's contacts, and those of a rigid pair one of whose
// bodies a robot link touches (a gripped object on the table), count as the speed of a point
// that far from the contact (omega * lever). With 0 the solve is Bullet's, row for row.
class ContactSpeedSolver : public btDeformableMultiBodyConstraintSolver {
 public:
  explicit ContactSpeedSolver(double lever_m) : lever_m_(lever_m) {}

  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;

 private:
  // Lists every row of this step's solve: where its impulse is and what turns a change of it
  // into the change of velocity the test reads.
  template <class Row>
  void Add(const Row& row, double scale);
  template <class Rows>
  void List(const Rows& rows, double scale);
  void ListRows();

  double lever_m_;
  std::vector<const btSimdScalar*> impulses_;  // every row of the step, set up at iteration 0
  std::vector<double> scales_;             // per row: lever (angular) or 1, over its effective mass
  std::vector<double> before_;             // per row: the impulse before the iteration
  std::vector<int> touched_;               // solver bodies a robot link touches this step
};

}  // namespace internal
}  // namespace nasgrasp
