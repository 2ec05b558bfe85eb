// World::AddMultiBody: a RobotDescription becomes one btMultiBody. Links joined by fixed joints
// are merged into one Bullet body (the "body" of their nearest movable or root ancestor), which
// keeps the solver small and avoids massless links.

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include <Eigen/Eigenvalues>
#include <map>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/physics/world_internal.h"

namespace nasgrasp {
namespace {

using internal::ToBt;

// One Bullet body: a movable (or root) link and everything fixed to it.
struct MergedBody {
  std::string root_link;          // the description link that gives the body its frame B
  const JointDesc* joint = nullptr;  // the movable joint that drives it (nullptr for the root)
  int parent_body = -1;           // index into the merged list; -1 for the root
  Eigen::Isometry3d X_ParentBodyJ = Eigen::Isometry3d::Identity();  // joint frame in parent B
  double mass = 0.0;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Zero();  // about com_B, in B axes
  std::vector<ShapeDesc> collisions;  // X_LS re-expressed in B
  std::vector<ShapeDesc> visuals;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> links;  // member links, X_BL
  Eigen::Isometry3d X_BI = Eigen::Isometry3d::Identity();  // principal inertial frame
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();
};

void AddLinkToBody(const LinkDesc& link, const Eigen::Isometry3d& X_BL, MergedBody* body) {
  body->links.emplace_back(link.name, X_BL);
  for (ShapeDesc shape : link.collisions) {
    shape.X_LS = X_BL * shape.X_LS;
    body->collisions.push_back(shape);
  }
  for (ShapeDesc shape : link.visuals) {
    shape.X_LS = X_BL * shape.X_LS;
    body->visuals.push_back(shape);
  }
  if (link.mass <= 0.0) return;
  // Combine inertias about the merged centre of mass (parallel-axis theorem).
  const Eigen::Isometry3d X_BI = X_BL * link.X_LI;
  const Eigen::Vector3d com = X_BI.translation();
  const Eigen::Matrix3d inertia =
      X_BI.linear() * link.inertia_diag.asDiagonal() * X_BI.linear().transpose();
  const double total = body->mass + link.mass;
  const Eigen::Vector3d new_com = (body->mass * body->com_B + link.mass * com) / total;
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  body->inertia_B = body->inertia_B + shift(body->mass, body->com_B - new_com) + inertia +
                    shift(link.mass, com - new_com);
  body->mass = total;
  body->com_B = new_com;
}

void FinishInertia(MergedBody* body) {
  if (body->mass <= 0.0) {
    // Bullet needs positive mass on movable links; give massless bodies a token one.
    body->mass = 1e-3;
    body->inertia_B = 1e-7 * Eigen::Matrix3d::Identity();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(body->inertia_B);
  Eigen::Matrix3d R = eigen.eigenvectors();
  if (R.determinant() < 0) R.col(2) *= -1.0;
  body->X_BI = Eigen::Isometry3d::Identity();
  body->X_BI.linear() = R;
  body->X_BI.translation() = body->com_B;
  body->principal = eigen.eigenvalues().cwiseMax(1e-9);
}

std::vector<MergedBody> MergeFixedLinks(const RobotDescription& robot) {
  std::vector<MergedBody> bodies;
  struct Pending {
    std::string link;
    int body;
    Eigen::Isometry3d X_BL;
  };
  const LinkDesc& root = robot.Root();
  bodies.emplace_back();
  bodies[0].root_link = root.name;
  std::vector<Pending> stack{{root.name, 0, Eigen::Isometry3d::Identity()}};
  while (!stack.empty()) {
    const Pending current = stack.back();
    stack.pop_back();
    const LinkDesc* link = robot.FindLink(current.link);
    if (link == nullptr) {
      throw std::runtime_error(robot.source + ": joint names unknown link '" + current.link + "'");
    }
    AddLinkToBody(*link, current.X_BL, &bodies[current.body]);
    const auto children = robot.ChildJoints(current.link);
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      const JointDesc* joint = *it;
      if (joint->type == JointType::kFixed) {
        stack.push_back({joint->child, current.body, current.X_BL * joint->X_PJ});
      } else {
        MergedBody child;
        child.root_link = joint->child;
        child.joint = joint;
        child.parent_body = current.body;
        child.X_ParentBodyJ = current.X_BL * joint->X_PJ;
        bodies.push_back(child);
        stack.push_back(
            {joint->child, static_cast<int>(bodies.size()) - 1, Eigen::Isometry3d::Identity()});
      }
    }
  }
  for (auto& body : bodies) FinishInertia(&body);
  return bodies;
}

const ContactMaterial& MaterialOf(
    const MergedBody& body, const ContactMaterial& fallback,
    const std::vector<std::pair<std::string, ContactMaterial>>& materials) {
  for (const auto& [name, material] : materials) {
    for (const auto& link : body.links) {
      if (link.first == name) return material;
    }
  }
  return fallback;
}

// The joints of bodies 1.. as Bullet links (link index of body b is b - 1; the base is -1).
void SetUpJoints(const std::vector<MergedBody>& bodies, btMultiBody* mb, MultiBodyHandle* handle) {
  const int num_links = static_cast<int>(bodies.size()) - 1;
  for (int b = 1; b <= num_links; ++b) {
    const MergedBody& body = bodies[b];
    const MergedBody& parent = bodies[body.parent_body];
    const JointDesc& joint = *body.joint;
    const Eigen::Isometry3d offset_in_parent = parent.X_BI.inverse() * body.X_ParentBodyJ;
    const Eigen::Isometry3d offset_in_child = body.X_BI.inverse();
    const btQuaternion rot_parent_to_this =
        ToBt(Eigen::Quaterniond(offset_in_child.linear() * offset_in_parent.linear().transpose()));
    const btVector3 axis = ToBt(offset_in_child.linear() * joint.axis_J);
    const btVector3 pivot_in_parent = ToBt(offset_in_parent.translation());
    const btVector3 pivot_to_com = ToBt(-offset_in_child.translation());
    const int link = b - 1;
    const int parent_link = body.parent_body - 1;
    if (joint.type == JointType::kRevolute) {
      mb->setupRevolute(link, static_cast<btScalar>(body.mass), ToBt(body.principal), parent_link,
                        rot_parent_to_this, axis, pivot_in_parent, pivot_to_com, true);
    } else {
      mb->setupPrismatic(link, static_cast<btScalar>(body.mass), ToBt(body.principal),
                         parent_link, rot_parent_to_this, axis, pivot_in_parent, pivot_to_com,
                         true);
    }
    mb->getLink(link).m_jointLowerLimit = static_cast<btScalar>(joint.lower);
    mb->getLink(link).m_jointUpperLimit = static_cast<btScalar>(joint.upper);
    mb->getLink(link).m_jointMaxForce = static_cast<btScalar>(joint.effort);
    mb->getLink(link).m_jointMaxVelocity = static_cast<btScalar>(joint.velocity);
    handle->joint_names[link] = joint.name;
    handle->joint_lower[link] = joint.lower;
    handle->joint_upper[link] = joint.upper;
    handle->joint_effort[link] = joint.effort;
    handle->joint_velocity[link] = joint.velocity;
  }
}

// Limit constraints for the limited joints, gear constraints for the mimic joints.
void AddJointConstraints(const RobotDescription& robot, const std::vector<MergedBody>& bodies, btMultiBody* mb,
                         const MultiBodyHandle& handle, double internal_step_s,
                         btDeformableMultiBodyDynamicsWorld* world,
                         std::vector<std::unique_ptr<btMultiBodyConstraint>>* constraints) {
  const int num_links = static_cast<int>(bodies.size()) - 1;
  for (int link = 0; link < num_links; ++link) {
    const JointDesc& joint = *bodies[link + 1].joint;
    // Revolute joints that can turn a full circle either way never reach their stops in practice
    // (the planner keeps references inside the limits); skipping them keeps the solver small.
    const bool limited = joint.type == JointType::kPrismatic ||
                         joint.upper - joint.lower < 4.0 * M_PI - 1e-6;
    if (limited) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(
          mb, link, static_cast<btScalar>(joint.lower), static_cast<btScalar>(joint.upper));
      world->addMultiBodyConstraint(limit.get());
      constraints->push_back(std::move(limit));
    }
    if (joint.mimic) {
      const int followed = handle.LinkIndexOfJoint(joint.mimic->joint);
      if (followed < 0) {
        throw std::runtime_error(robot.source + ": joint '" + joint.name + "' mimics '" +
                                 joint.mimic->joint + "', which is not a movable joint");
      }
      // The gear keeps qdot_followed + ratio * qdot_this = 0.
      auto gear = std::make_unique<btMultiBodyGearConstraint>(
          mb, followed, mb, link, btVector3(0, 0, 0), btVector3(0, 0, 0),
          btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(static_cast<btScalar>(-1.0 / joint.mimic->multiplier));
      gear->setErp(1.0f);
      gear->setMaxAppliedImpulse(static_cast<btScalar>(1e4 * internal_step_s));
      world->addMultiBodyConstraint(gear.get());
      constraints->push_back(std::move(gear));
    }
  }
}

}  // namespace

MultiBodyHandle& World::AddMultiBody(
    const RobotDescription& robot, const Eigen::Isometry3d& X_WR, bool fixed_base,
    const ContactMaterial& default_material,
    const std::vector<std::pair<std::string, ContactMaterial>>& materials) {
  const std::vector<MergedBody> bodies = MergeFixedLinks(robot);
  const int num_links = static_cast<int>(bodies.size()) - 1;
  const MergedBody& base = bodies[0];
  auto mb = std::make_unique<btMultiBody>(num_links, static_cast<btScalar>(base.mass),
                                          ToBt(base.principal), fixed_base, false);
  mb->setBaseWorldTransform(ToBt(X_WR * base.X_BI));
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);

  auto handle = std::make_unique<MultiBodyHandle>();
  handle->multibody = mb.get();
  handle->joint_names.resize(num_links);
  handle->joint_lower.resize(num_links);
  handle->joint_upper.resize(num_links);
  handle->joint_effort.resize(num_links);
  handle->joint_velocity.resize(num_links);
  handle->link_bodies.resize(num_links + 1);

  SetUpJoints(bodies, mb.get(), handle.get());
  mb->finalizeMultiDof();

  for (int b = 0; b <= num_links; ++b) {
    const MergedBody& body = bodies[b];
    for (const auto& [name, X_BL] : body.links) {
      handle->link_frames.push_back({name, {b - 1, body.X_BI.inverse() * X_BL}});
    }
    if (body.collisions.empty()) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(mb.get(), b - 1);
    collider->setCollisionShape(MakeShape(body.collisions, body.X_BI));
    const ContactMaterial& material = MaterialOf(body, default_material, materials);
    collider->setFriction(static_cast<btScalar>(material.friction));
    collider->setSpinningFriction(static_cast<btScalar>(material.spinning_friction));
    collider->setRollingFriction(static_cast<btScalar>(material.rolling_friction));
    if (!config_.robot_rolling_friction) collider->setUserIndex2(internal::kNoRollingContact);
    collider->setRestitution(static_cast<btScalar>(material.restitution));
    const bool static_base = fixed_base && b == 0;
    const int group = static_base ? btBroadphaseProxy::StaticFilter
                                  : btBroadphaseProxy::DefaultFilter;
    const int mask = static_base ? (btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : btBroadphaseProxy::AllFilter;
    if (b == 0) {
      mb->setBaseCollider(collider.get());
    } else {
      mb->getLink(b - 1).m_collider = collider.get();
    }
    world_->addCollisionObject(collider.get(), group, mask);
    BodyInfo info{{}, robot.name + "/" + body.root_link, {}};
    for (ShapeDesc visual : body.visuals) {
      visual.X_LS = body.X_BI.inverse() * visual.X_LS;
      info.visuals.push_back(visual);
    }
    handle->link_bodies[b] = Register(std::move(info), collider.get());
    impl_->colliders.push_back(std::move(collider));
  }

  world_->addMultiBody(mb.get());
  AddJointConstraints(robot, bodies, mb.get(), *handle, internal_step_s(), world_.get(),
                      &impl_->multibody_constraints);

  // Place every collider where the joint positions (all zero) put it.
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb->forwardKinematics(scratch_q, scratch_m);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  impl_->multibodies.push_back(std::move(mb));
  multibodies_.push_back(std::move(handle));
  return *multibodies_.back();
}

MotorId World::AddJointMotor(const MultiBodyHandle& body, int link, const JointMotorConfig& config) {
  auto motor = std::make_unique<btMultiBodyJointMotor>(body.multibody, link, 0,
                                                       static_cast<btScalar>(config.max_force_n * internal_step_s()));
  if (config.erp) motor->setErp(static_cast<btScalar>(*config.erp));
  if (config.max_speed) motor->setRhsClamp(static_cast<btScalar>(*config.max_speed));
  world_->addMultiBodyConstraint(motor.get());
  impl_->motors.push_back(std::move(motor));
  return MotorId{static_cast<int>(impl_->motors.size()) - 1};
}

static btMultiBodyJointMotor& MotorOf(const std::vector<std::unique_ptr<btMultiBodyJointMotor>>& motors, MotorId id) {
  if (id.value < 0 || id.value >= static_cast<int>(motors.size())) {
    throw std::out_of_range("no motor with id " + std::to_string(id.value));
  }
  return *motors[id.value];
}

void World::SetMotorPositionTarget(MotorId motor, double position, double kp) {
  MotorOf(impl_->motors, motor).setPositionTarget(static_cast<btScalar>(position), static_cast<btScalar>(kp));
}

void World::SetMotorVelocityTarget(MotorId motor, double velocity, double kd) {
  MotorOf(impl_->motors, motor).setVelocityTarget(static_cast<btScalar>(velocity), static_cast<btScalar>(kd));
}

void World::SetMotorMaxForce(MotorId motor, double max_force_n) {
  MotorOf(impl_->motors, motor).setMaxAppliedImpulse(static_cast<btScalar>(max_force_n * internal_step_s()));
}

double World::MotorForce(MotorId motor) const {
  return std::abs(MotorOf(impl_->motors, motor).getAppliedImpulse(0)) / internal_step_s();
}

Eigen::Isometry3d World::LinkPose(const MultiBodyHandle& body, const MultiBodyHandle::LinkFrame& frame) const {
  const BodyId id = body.link_bodies[frame.bullet_link + 1];
  if (id != BodyId{}) return BodyPose(*FindBody(id)) * frame.X_BodyL;
  const btMultiBody* mb = body.multibody;
  const btTransform X_WBody = frame.bullet_link < 0 ? mb->getBaseWorldTransform()
                                                    : mb->getLink(frame.bullet_link).m_cachedWorldTransform;
  return internal::ToEigen(X_WBody) * frame.X_BodyL;
}

}  // namespace nasgrasp
