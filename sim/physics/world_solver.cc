#include "sim/physics/world_solver.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>

namespace nasgrasp {
namespace internal {

template <class Row>
void ContactSpeedSolver::Add(const Row& row, double scale) {
  impulses_.push_back(&row.m_appliedImpulse);
  scales_.push_back(scale / row.m_jacDiagABInv);  // Bullet's rows return impulse / that
}

template <class Rows>
void ContactSpeedSolver::List(const Rows& rows, double scale) {
  for (int i = 0; i < rows.size(); ++i) Add(rows[i], scale);
}

void ContactSpeedSolver::ListRows() {
  impulses_.clear();
  scales_.clear();
  List(m_multiBodyNonContactConstraints, 1.0);
  List(m_multiBodyNormalContactConstraints, 1.0);
  List(m_multiBodyFrictionContactConstraints, 1.0);
  List(m_multiBodyTorsionalFrictionContactConstraints, lever_m_);  // a robot link's rolling rows
  List(m_multiBodySpinningFrictionContactConstraints, lever_m_);   // and spinning rows
  List(m_tmpSolverNonContactConstraintPool, 1.0);
  List(m_tmpSolverContactConstraintPool, 1.0);
  List(m_tmpSolverContactFrictionConstraintPool, 1.0);
  // Rigid pairs' rolling and spinning rows (an object on the table) keep Bullet's rule, unless
  // one of the two bodies touches a robot link: a free object's rolling resistance needs them
  // converged (the rolling rows of the known-answer table), a gripped one's hardly matters.
  touched_.clear();
  auto note = [&](const btMultiBody* multibody, int body) {  // a moving rigid body, not the table
    if (multibody != nullptr || body < 0) return;
    const btRigidBody* rigid = m_tmpSolverBodyPool[body].m_originalBody;
    if (rigid != nullptr && rigid->getInvMass() > 0) touched_.push_back(body);
  };
  for (int i = 0; i < m_multiBodyNormalContactConstraints.size(); ++i) {
    const btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints[i];
    note(row.m_multiBodyA, row.m_solverBodyIdA);
    note(row.m_multiBodyB, row.m_solverBodyIdB);
  }
  auto touched = [&](int body) { return std::find(touched_.begin(), touched_.end(), body) != touched_.end(); };
  for (int i = 0; i < m_tmpSolverContactRollingFrictionConstraintPool.size(); ++i) {
    const btSolverConstraint& row = m_tmpSolverContactRollingFrictionConstraintPool[i];
    const bool gripped = touched(row.m_solverBodyIdA) || touched(row.m_solverBodyIdB);
    Add(row, gripped ? lever_m_ : 1.0);
  }
  before_.resize(impulses_.size());
}

btScalar ContactSpeedSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                                  btPersistentManifold** manifolds, int num_manifolds,
                                                  btTypedConstraint** constraints, int num_constraints,
                                                  const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  if (lever_m_ <= 0.0) {
    return btDeformableMultiBodyConstraintSolver::solveSingleIteration(
        iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  }
  if (iteration == 0) ListRows();  // the rows were set up for this step and stay put until it ends
  for (std::size_t i = 0; i < impulses_.size(); ++i) before_[i] = *impulses_[i];
  btDeformableMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds, num_manifolds,
                                                              constraints, num_constraints, info, debug_drawer);
  double residual = 0.0;
  for (std::size_t i = 0; i < impulses_.size(); ++i) {
    const double change = (*impulses_[i] - before_[i]) * scales_[i];
    residual = std::max(residual, change * change);
  }
  return static_cast<btScalar>(residual);
}

}  // namespace internal
}  // namespace nasgrasp
