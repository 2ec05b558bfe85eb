#include "sim/robot.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "sim/bullet_conversions.h"
#include "sim/source_root.h"
#include "sim/urdf_parser.h"

namespace nasgrasp {

using internal::ToEigen;

const std::vector<std::string>& Ur5JointNames() {
  static const std::vector<std::string> names{"shoulder_pan_joint", "shoulder_lift_joint",
                                              "elbow_joint",        "wrist_1_joint",
                                              "wrist_2_joint",      "wrist_3_joint"};
  return names;
}

std::shared_ptr<const RobotDescription> LoadUr5WithGripper(const RobotConfig& config) {
  const std::string ur5_path =
      config.ur5_urdf.empty() ? DataPath("robots/ur5/ur5.urdf") : config.ur5_urdf;
  const std::string gripper_path = config.gripper_urdf.empty()
                                       ? DataPath("robots/gripper/parallel_gripper.urdf")
                                       : config.gripper_urdf;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const RobotDescription>> cache;
  const std::string key = ur5_path + "|" + gripper_path;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  auto robot = std::make_shared<RobotDescription>(ParseUrdfFile(ur5_path));
  robot->Attach(ParseUrdfFile(gripper_path), "tool0", Eigen::Isometry3d::Identity(),
                "gripper_mount");
  cache[key] = robot;
  return robot;
}

Robot::Robot(World* world, const RobotConfig& config, const JointVector& q_initial)
    : world_(world), config_(config) {
  const auto& g = config.gripper;
  if (!(g.force_limit_n > 0.0 && g.force_limit_n <= 250.0)) {
    throw std::invalid_argument("gripper force_limit_n must be in (0, 250] N, got " +
                                std::to_string(g.force_limit_n));
  }
  const auto description = LoadUr5WithGripper(config);
  ContactMaterial links;
  links.friction = config.link_friction;
  ContactMaterial pads;
  pads.friction = g.pad_friction;
  pads.spinning_friction = g.pad_spinning_friction;
  const JointDesc* left = description->FindJoint(config.left_finger_joint);
  const JointDesc* right = description->FindJoint(config.right_finger_joint);
  if (left == nullptr || right == nullptr) {
    throw std::runtime_error(description->source + ": gripper needs joints '" +
                             config.left_finger_joint + "' and '" + config.right_finger_joint +
                             "'");
  }
  handle_ = &world->AddMultiBody(*description, Eigen::Isometry3d::Identity(), true, links,
                                 {{left->child, pads}, {right->child, pads}});
  btMultiBody* mb = handle_->multibody;

  for (int i = 0; i < 6; ++i) {
    const int link = handle_->LinkIndexOfJoint(Ur5JointNames()[i]);
    if (link < 0) {
      throw std::runtime_error(description->source + ": no joint '" + Ur5JointNames()[i] + "'");
    }
    arm_links_[i] = link;
    limits_.lower[i] = handle_->joint_lower[link];
    limits_.upper[i] = handle_->joint_upper[link];
    velocity_limits_[i] = handle_->joint_velocity[link];
    effort_limits_[i] = handle_->joint_effort[link];
  }
  left_link_ = handle_->LinkIndexOfJoint(config.left_finger_joint);
  right_link_ = handle_->LinkIndexOfJoint(config.right_finger_joint);

  const auto* flange = handle_->FindLinkFrame("tool0");
  const auto* tcp = handle_->FindLinkFrame(config.tcp_link);
  if (flange == nullptr || tcp == nullptr) {
    throw std::runtime_error(description->source + ": needs links 'tool0' and '" +
                             config.tcp_link + "'");
  }
  flange_frame_ = *flange;
  tcp_frame_ = *tcp;
  if (flange_frame_.bullet_link != tcp_frame_.bullet_link) {
    throw std::runtime_error("the TCP link must be rigidly attached to tool0");
  }
  X_FT_ = flange_frame_.X_BodyL.inverse() * tcp_frame_.X_BodyL;

  // Start: arm at q_initial, gripper fully open.
  for (int i = 0; i < 6; ++i) mb->setJointPos(arm_links_[i], static_cast<btScalar>(q_initial[i]));
  const double open = handle_->joint_upper[left_link_];
  if (std::abs(handle_->joint_upper[left_link_] + handle_->joint_upper[right_link_] - config.gripper.stroke_m) > 1e-6) {
    throw std::runtime_error("the gripper URDF's finger limits open " +
                             std::to_string(handle_->joint_upper[left_link_] + handle_->joint_upper[right_link_]) +
                             " m, but gripper.stroke_m is " + std::to_string(config.gripper.stroke_m) + " m");
  }
  mb->setJointPos(left_link_, static_cast<btScalar>(open));
  mb->setJointPos(right_link_, static_cast<btScalar>(open));
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb->forwardKinematics(scratch_q, scratch_m);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  AddMotors(q_initial);
  SortColliders();
}

void Robot::AddMotors(const JointVector& q_initial) {
  World* world = world_;
  const RobotConfig& config = config_;
  for (int i = 0; i < 6; ++i) {
    JointMotorConfig motor;
    motor.max_force_n = effort_limits_[i];
    motor.erp = 1.0;
    motor.max_speed = velocity_limits_[i];  // the velocity target never exceeds the joint's limit
    arm_motors_[i] = world->AddJointMotor(*handle_, arm_links_[i], motor);
    world->SetMotorPositionTarget(arm_motors_[i], q_initial[i], config.arm.position_gain);
    world->SetMotorVelocityTarget(arm_motors_[i], 0.0, config.arm.velocity_gain);
  }
  gripper_motor_ = world->AddJointMotor(*handle_, left_link_, JointMotorConfig{});
  CommandGripper(config.gripper.open_speed_mps, config.gripper.force_limit_n);
}

void Robot::SortColliders() {
  for (int b = 0; b < static_cast<int>(handle_->link_bodies.size()); ++b) {
    const BodyId body = handle_->link_bodies[b];
    if (body == BodyId{}) continue;
    const int link = b - 1;
    if (link == left_link_ || link == right_link_) {
      fingers_.push_back(body);
    } else {
      non_fingers_.push_back(body);
    }
  }
}

Robot::~Robot() = default;

void Robot::ResetArm(const JointVector& q) {
  btMultiBody* mb = handle_->multibody;
  for (int i = 0; i < 6; ++i) {
    mb->setJointPos(arm_links_[i], static_cast<btScalar>(q[i]));
    mb->setJointVel(arm_links_[i], 0);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb->forwardKinematics(scratch_q, scratch_m);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  CommandArm(q, JointVector::Zero());
}

JointVector Robot::ArmPositions() const {
  JointVector q;
  for (int i = 0; i < 6; ++i) q[i] = handle_->multibody->getJointPos(arm_links_[i]);
  return q;
}

JointVector Robot::ArmVelocities() const {
  JointVector qd;
  for (int i = 0; i < 6; ++i) qd[i] = handle_->multibody->getJointVel(arm_links_[i]);
  return qd;
}

void Robot::CommandArm(const JointVector& q_ref, const JointVector& qd_ref) {
  for (int i = 0; i < 6; ++i) {
    world_->SetMotorPositionTarget(arm_motors_[i], q_ref[i], config_.arm.position_gain);
    world_->SetMotorVelocityTarget(arm_motors_[i], qd_ref[i], config_.arm.velocity_gain);
  }
}

void Robot::CommandGripper(double speed_mps, double force_limit_n) {
  // One actuator drives the left finger; the gear makes the right one follow, so the actuator
  // must push twice the per-pad force: it balances both pads' reactions.
  world_->SetMotorVelocityTarget(gripper_motor_, speed_mps, 1.0);
  world_->SetMotorMaxForce(gripper_motor_, 2.0 * force_limit_n);
}

double Robot::GripperForce() const {
  return 0.5 * world_->MotorForce(gripper_motor_);
}

double Robot::Opening() const {
  return handle_->multibody->getJointPos(left_link_) +
         handle_->multibody->getJointPos(right_link_);
}

double Robot::OpeningRate() const {
  return handle_->multibody->getJointVel(left_link_) +
         handle_->multibody->getJointVel(right_link_);
}

double Robot::FingerAsymmetry() const {
  return handle_->multibody->getJointPos(left_link_) -
         handle_->multibody->getJointPos(right_link_);
}

Eigen::Isometry3d Robot::LinkPose(const MultiBodyHandle::LinkFrame& frame) const {
  const btMultiBody* mb = handle_->multibody;
  const BodyId body = handle_->link_bodies[frame.bullet_link + 1];
  if (body != BodyId{}) return world_->BodyPose(*world_->FindBody(body)) * frame.X_BodyL;
  const btTransform X_WBody = frame.bullet_link < 0 ? mb->getBaseWorldTransform()
                                                    : mb->getLink(frame.bullet_link).m_cachedWorldTransform;
  return ToEigen(X_WBody) * frame.X_BodyL;
}

Eigen::Isometry3d Robot::X_WF() const { return LinkPose(flange_frame_); }

Eigen::Isometry3d Robot::X_WT() const { return LinkPose(tcp_frame_); }

}  // namespace nasgrasp
