#include "sim/physics/world.h"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <LinearMath/btPoolAllocator.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/physics/world_internal.h"

namespace nasgrasp {

using internal::ToBt;
using internal::ToEigen;

int MultiBodyHandle::LinkIndexOfJoint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joint_names.size(); ++i) {
    if (joint_names[i] == joint_name) return static_cast<int>(i);
  }
  return -2;
}

const MultiBodyHandle::LinkFrame* MultiBodyHandle::FindLinkFrame(
    const std::string& link_name) const {
  for (const auto& [name, frame] : link_frames) {
    if (name == link_name) return &frame;
  }
  return nullptr;
}

namespace {

constexpr int kPoolSize = 256;  // contact manifolds and collision algorithms per world

// The settings a world can be built with. @throws std::invalid_argument naming the field.
void CheckConfig(const WorldConfig& config) {
  if (!(config.time_step_s > 0.0 && config.time_step_s <= 0.01)) {
    throw std::invalid_argument("WorldConfig.time_step_s must be in (0, 0.01] s");
  }
  if (config.solver_iterations < 1) {
    throw std::invalid_argument("WorldConfig.solver_iterations must be >= 1");
  }
  if (!(config.angular_residual_lever_m >= 0.0 && config.angular_residual_lever_m <= 1.0)) {
    throw std::invalid_argument("WorldConfig.angular_residual_lever_m must be in [0, 1] m");
  }
  if (config.convex_multipoint_iterations < 0 || config.convex_multipoint_iterations > 16) {
    throw std::invalid_argument("WorldConfig.convex_multipoint_iterations must be in 0..16");
  }
  if (config.substeps < 1 || config.substeps > 64) {
    throw std::invalid_argument("WorldConfig.substeps must be in 1..64");
  }
}

}  // namespace

namespace internal {

void InstallRollingFrictionRule() {
  static std::once_flag once;
  std::call_once(once, [] {
    gCalculateCombinedRollingFrictionCallback = [](const btCollisionObject* a, const btCollisionObject* b) {
      if (a->getUserIndex2() == kNoRollingContact || b->getUserIndex2() == kNoRollingContact) return btScalar(0);
      return btManifoldResult::calculateCombinedRollingFriction(a, b);
    };
  });
}

}  // namespace internal

World::World(const WorldConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  CheckConfig(config);
  internal::InstallRollingFrictionRule();
  // Bullet's default pools hold 4,096 contact manifolds and 4,096 collision algorithms, several MB
  // written at construction: the labeller builds a world per candidate, and in a profile of the
  // dataset generator that cost more than the contacts did. A scene here has a few dozen pairs;
  // past the pools Bullet allocates from the heap.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
  impl_->collision_config = std::make_unique<btSoftBodyRigidBodyCollisionConfiguration>(pools);
  // A round shape against a flat pad gives one contact point per step; perturbing it (Bullet's
  // multipoint iterations) fills the manifold so a cylinder holds what the friction law says
  // (docs/physics.md, friction law).
  if (config.convex_multipoint_iterations > 0) {
    impl_->collision_config->setConvexConvexMultipointIterations(config.convex_multipoint_iterations, 3);
    impl_->collision_config->setPlaneConvexMultipointIterations(config.convex_multipoint_iterations, 3);
  }
  impl_->dispatcher = std::make_unique<btCollisionDispatcher>(impl_->collision_config.get());
  if (!config.object_pairs_separating_axis_test) {  // hull-hull pairs by GJK/EPA, the same multipoints
    impl_->hull_pair_depth_solver = std::make_unique<btGjkEpaPenetrationDepthSolver>();
    impl_->hull_pair_algorithm =
        std::make_unique<internal::HullPairAlgorithm::CreateFunc>(impl_->hull_pair_depth_solver.get());
    impl_->hull_pair_algorithm->m_numPerturbationIterations = config.convex_multipoint_iterations;
    impl_->hull_pair_algorithm->m_minimumPointsPerturbationThreshold = 3;
    impl_->dispatcher->registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                                   impl_->hull_pair_algorithm.get());
  }
  if (config.separating_axis_test && config.table_contact_known_normal) InstallTableContacts();
  impl_->broadphase = std::make_unique<btDbvtBroadphase>();
  impl_->deformable_solver =
      std::make_unique<internal::TolerantDeformableSolver>(config.deformable_tolerance);
  impl_->solver = std::make_unique<internal::ContactSpeedSolver>(config.angular_residual_lever_m);
  impl_->solver->setDeformableSolver(impl_->deformable_solver.get());
  world_ = std::make_unique<btDeformableMultiBodyDynamicsWorld>(
      impl_->dispatcher.get(), impl_->broadphase.get(), impl_->solver.get(),
      impl_->collision_config.get(), impl_->deformable_solver.get());
  const btVector3 gravity(0, 0, static_cast<btScalar>(-config.gravity_mps2));
  world_->setGravity(gravity);
  // The soft-body world info defaults to Y up.
  world_->getWorldInfo().m_gravity = gravity;
  world_->getWorldInfo().m_sparsesdf.Initialize();
  world_->getSolverInfo().m_numIterations = config.solver_iterations;
  // Stop iterating once the constraint residual is this small (pybullet's default).
  world_->getSolverInfo().m_leastSquaresResidualThreshold =
      static_cast<btScalar>(config.solver_residual_threshold);
  world_->getSolverInfo().m_timeStep = static_cast<btScalar>(internal_step_s());
  // Explicit integration: Bullet 3.24's implicit deformable solve is broken (NaN on contact).
  world_->setImplicit(false);
  world_->setLineSearch(false);
  // Reproducible runs: contact pairs in a fixed order.
  world_->getDispatchInfo().m_deterministicOverlappingPairs = true;
  world_->getDispatchInfo().m_enableSatConvex = config.separating_axis_test;
  if (config.articulated_warm_starting) {
    world_->getSolverInfo().m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  }

  ShapeDesc slab;
  slab.kind = ShapeDesc::Kind::kBox;
  slab.box_size = config.table_size_m;
  slab.rgba = Eigen::Vector4f(0.55f, 0.42f, 0.30f, 1.0f);
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = Eigen::Vector3d(config.table_center_xy_m.x(), config.table_center_xy_m.y(),
                                       -0.5 * config.table_size_m.z());
  ContactMaterial table_material;
  table_material.friction = config.table_friction;
  const BodyId table = AddRigidBody("table", {slab}, 0.0, X_WT, table_material);
  FindRigidBody(table)->setUserIndex3(internal::kTableTop);
}

void World::InstallTableContacts() {
  auto* bullet = static_cast<btConvexConvexAlgorithm::CreateFunc*>(
      impl_->collision_config->getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
  // The dispatcher places algorithms in pool slots of a fixed size without checking it.
  if (static_cast<int>(sizeof(internal::TableContactAlgorithm)) >
      impl_->collision_config->getCollisionAlgorithmPool()->getElementSize()) {
    throw std::logic_error("TableContactAlgorithm does not fit Bullet's collision algorithm pool");
  }
  impl_->table_contact_algorithm = std::make_unique<internal::TableContactAlgorithm::CreateFunc>(bullet);
  impl_->dispatcher->registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                                 impl_->table_contact_algorithm.get());
  impl_->dispatcher->registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                                 impl_->table_contact_algorithm.get());
}

World::~World() {
  for (auto& body : impl_->soft_bodies) world_->removeSoftBody(body.get());
  for (auto& motor : impl_->motors) world_->removeMultiBodyConstraint(motor.get());
  for (auto& constraint : impl_->multibody_constraints) {
    world_->removeMultiBodyConstraint(constraint.get());
  }
  for (auto& handle : multibodies_) world_->removeMultiBody(handle->multibody);
  for (auto& collider : impl_->colliders) world_->removeCollisionObject(collider.get());
  for (auto& body : impl_->rigid_bodies) world_->removeRigidBody(body.get());
  world_.reset();
}

namespace {

// A mesh part collides as the convex hull of its points. Against the pads, the table and other
// hulls (all with polyhedral features) Bullet clips the two polyhedra and puts the contact on
// their faces, margin not included, so the hull rests and is gripped on the mesh's surface.
std::unique_ptr<btConvexHullShape> MakeHull(const TriangleMesh& mesh) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& v : mesh.vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  hull->initializePolyhedralFeatures();
  return hull;
}

}  // namespace

btCollisionShape* World::MakeShape(const std::vector<ShapeDesc>& shapes,
                                   const Eigen::Isometry3d& X_FrameCompound) {
  auto make_one = [&](const ShapeDesc& shape) -> btCollisionShape* {
    std::unique_ptr<btCollisionShape> out;
    switch (shape.kind) {
      case ShapeDesc::Kind::kBox:
        out = std::make_unique<btBoxShape>(ToBt(0.5 * shape.box_size));
        // A box against a convex hull then uses polyhedral clipping (a full contact manifold)
        // instead of GJK with perturbed extra points, which puts phantom deep contacts on thin
        // hull parts (docs/physics.md, multipoint iterations).
        static_cast<btBoxShape*>(out.get())->initializePolyhedralFeatures();
        break;
      case ShapeDesc::Kind::kCylinder:
        out = std::make_unique<btCylinderShapeZ>(
            ToBt(Eigen::Vector3d(shape.radius, shape.radius, 0.5 * shape.length)));
        break;
      case ShapeDesc::Kind::kSphere:
        out = std::make_unique<btSphereShape>(static_cast<btScalar>(shape.radius));
        break;
      case ShapeDesc::Kind::kMesh:
        if (!shape.mesh) throw std::logic_error("ShapeDesc kMesh without a loaded mesh");
        out = MakeHull(*shape.mesh);
        break;
    }
    out->setMargin(static_cast<btScalar>(config_.collision_margin_m));
    btCollisionShape* raw = out.get();
    impl_->shapes.push_back(std::move(out));
    return raw;
  };
  const Eigen::Isometry3d X_CompoundFrame = X_FrameCompound.inverse();
  if (shapes.size() == 1 && (X_CompoundFrame * shapes[0].X_LS).isApprox(
                                Eigen::Isometry3d::Identity(), 1e-12)) {
    return make_one(shapes[0]);
  }
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& shape : shapes) {
    compound->addChildShape(ToBt(X_CompoundFrame * shape.X_LS), make_one(shape));
  }
  btCollisionShape* raw = compound.get();
  impl_->shapes.push_back(std::move(compound));
  return raw;
}

BodyId World::Register(BodyInfo info, btCollisionObject* object) {
  info.id = BodyId{static_cast<int>(bodies_.size()) + 1};
  object->setUserIndex(info.id.value);  // how contacts name their bodies
  bodies_.push_back(std::move(info));
  impl_->body_objects.push_back(object);
  return bodies_.back().id;
}

const btCollisionObject* World::CollisionObject(BodyId id) const {
  if (id.value < 1 || id.value > static_cast<int>(impl_->body_objects.size())) {
    throw std::out_of_range("no body with id " + std::to_string(id.value));
  }
  return impl_->body_objects[id.value - 1];
}

BodyId World::AddRigidBody(const std::string& name, const std::vector<ShapeDesc>& shapes,
                        double mass_kg, const Eigen::Isometry3d& X_WO,
                        const ContactMaterial& material,
                        const Eigen::Vector3d* principal_inertia) {
  if (shapes.empty()) throw std::invalid_argument("rigid body '" + name + "' has no shapes");
  btCollisionShape* shape = MakeShape(shapes, Eigen::Isometry3d::Identity());
  btVector3 inertia(0, 0, 0);
  if (mass_kg > 0.0) {
    if (principal_inertia != nullptr) {
      inertia = ToBt(*principal_inertia);
    } else {
      shape->calculateLocalInertia(static_cast<btScalar>(mass_kg), inertia);
    }
  }
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass_kg), nullptr, shape,
                                                inertia);
  info.m_startWorldTransform = ToBt(X_WO);
  info.m_friction = static_cast<btScalar>(material.friction);
  info.m_rollingFriction = static_cast<btScalar>(material.rolling_friction);
  info.m_spinningFriction = static_cast<btScalar>(material.spinning_friction);
  info.m_restitution = static_cast<btScalar>(material.restitution);
  auto body = std::make_unique<btRigidBody>(info);
  body->setSleepingThresholds(0, 0);  // never below: asleep only through PutToSleep
  world_->addRigidBody(body.get());
  const BodyId id = Register(BodyInfo{{}, name, shapes}, body.get());
  impl_->rigid_body_ids.push_back(id);
  impl_->rigid_bodies.push_back(std::move(body));
  return id;
}

btRigidBody* World::FindRigidBody(BodyId id) const {
  for (std::size_t i = 0; i < impl_->rigid_body_ids.size(); ++i) {
    if (impl_->rigid_body_ids[i] == id) return impl_->rigid_bodies[i].get();
  }
  throw std::out_of_range("no rigid body with id " + std::to_string(id.value));
}

Eigen::Isometry3d World::RigidBodyPose(BodyId id) const {
  return ToEigen(FindRigidBody(id)->getWorldTransform());
}

Eigen::Vector3d World::RigidBodyLinearVelocity(BodyId id) const {
  return ToEigen(FindRigidBody(id)->getLinearVelocity());
}

void World::SetRigidBodyVelocity(BodyId id, const Eigen::Vector3d& v_W, const Eigen::Vector3d& w_W) {
  btRigidBody* body = FindRigidBody(id);
  body->activate(true);
  body->setLinearVelocity(ToBt(v_W));
  body->setAngularVelocity(ToBt(w_W));
}

void World::PutToSleep(BodyId id) {
  btRigidBody* body = FindRigidBody(id);
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  body->forceActivationState(ISLAND_SLEEPING);
}

bool World::Asleep(BodyId id) const { return FindRigidBody(id)->getActivationState() == ISLAND_SLEEPING; }

void World::SetRigidBodyPose(BodyId id, const Eigen::Isometry3d& X_WO) {
  btRigidBody* body = FindRigidBody(id);
  body->activate(true);
  body->setWorldTransform(ToBt(X_WO));
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
}

const BodyInfo* World::FindBody(BodyId id) const {
  if (id.value < 1 || id.value > static_cast<int>(bodies_.size())) return nullptr;
  return &bodies_[id.value - 1];
}

Eigen::Isometry3d World::BodyPose(const BodyInfo& body) const {
  return ToEigen(CollisionObject(body.id)->getWorldTransform());
}

std::string World::BodyName(BodyId id) const {
  const BodyInfo* body = FindBody(id);
  return body != nullptr ? body->name : "?";
}

std::optional<std::string> World::Step() {
  const auto internal_dt = static_cast<btScalar>(internal_step_s());
  for (int k = 0; k < config_.substeps; ++k) world_->stepSimulation(internal_dt, 0, internal_dt);
  time_s_ += config_.time_step_s;
  const double limit = config_.max_body_speed_mps;
  for (const auto& handle : multibodies_) {
    const btMultiBody* mb = handle->multibody;
    const double base_speed = mb->getBaseVel().length();
    if (!std::isfinite(base_speed) || base_speed > limit) {
      return "multibody base speed " + std::to_string(base_speed) + " m/s";
    }
    for (int i = 0; i < mb->getNumLinks(); ++i) {
      if (mb->getLink(i).m_dofCount == 0) continue;
      const double q = mb->getJointPos(i);
      const double qd = mb->getJointVel(i);
      if (!std::isfinite(q) || !std::isfinite(qd) || std::abs(qd) > limit) {
        return "joint '" + handle->joint_names[i] + "' position " + std::to_string(q) +
               ", velocity " + std::to_string(qd);
      }
    }
  }
  for (std::size_t i = 0; i < impl_->soft_bodies.size(); ++i) {
    const btSoftBody& body = *impl_->soft_bodies[i];
    for (int n = 0; n < body.m_nodes.size(); ++n) {
      const double speed = body.m_nodes[n].m_v.length();
      const double distance = body.m_nodes[n].m_x.length();
      // A slow blow-up spreads the nodes apart without any one of them moving fast.
      if (!std::isfinite(speed) || !std::isfinite(distance) || speed > limit || distance > 100.0) {
        return "soft body '" + FindBody(impl_->soft_body_ids[i])->name + "' node speed " +
               std::to_string(speed) + " m/s";
      }
    }
  }
  for (std::size_t i = 0; i < impl_->rigid_bodies.size(); ++i) {
    const btRigidBody& body = *impl_->rigid_bodies[i];
    const double speed = body.getLinearVelocity().length();
    const double spin = body.getAngularVelocity().length();
    const std::string name = FindBody(impl_->rigid_body_ids[i])->name;
    if (!std::isfinite(body.getWorldTransform().getOrigin().length())) {
      return "body '" + name + "' position is not finite (NaN or infinite)";
    }
    if (!std::isfinite(speed) || !std::isfinite(spin) || speed > limit) {
      return "body '" + name + "' speed " + std::to_string(speed) + " m/s, spin " + std::to_string(spin) + " rad/s";
    }
  }
  return std::nullopt;
}

double World::NormalForceBetween(BodyId a, BodyId b) const {
  double force = 0.0;
  ForEachContact([&](BodyId x, BodyId y, double f, double) {
    if ((x == a && y == b) || (x == b && y == a)) force += f;
  });
  return force;
}

double World::NormalForceWithAny(BodyId a, const std::vector<BodyId>& others) const {
  double largest = 0.0;
  for (const BodyId other : others) {
    largest = std::max(largest, NormalForceBetween(a, other));
  }
  return largest;
}

void World::ForEachContact(const std::function<void(BodyId, BodyId, double, double)>& f) const {
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    double impulse = 0.0;
    double closest = std::numeric_limits<double>::infinity();
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      impulse += manifold->getContactPoint(p).getAppliedImpulse();
      closest = std::min<double>(closest, manifold->getContactPoint(p).getDistance());
    }
    f(BodyId{manifold->getBody0()->getUserIndex()}, BodyId{manifold->getBody1()->getUserIndex()},
      impulse / internal_step_s(), closest);
  }
}

bool World::Touching(BodyId a, BodyId b, double distance_m) const {
  bool touching = false;
  ForEachContact([&](BodyId x, BodyId y, double, double closest) {
    if (((x == a && y == b) || (x == b && y == a)) && closest < distance_m) touching = true;
  });
  return touching;
}

}  // namespace nasgrasp
