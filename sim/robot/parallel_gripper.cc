#include "sim/robot/parallel_gripper.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>
#include <stdexcept>

#include "sim/robot/robot.h"

namespace nasgrasp {

ContactMaterial ParallelGripper::LinkMaterial(const RobotConfig& config) {
  ContactMaterial links;
  links.friction = config.link_friction;
  return links;
}

std::vector<std::pair<std::string, ContactMaterial>> ParallelGripper::PadMaterials(const RobotDescription& robot,
                                                                                 const RobotConfig& config) {
  const JointDesc* left = robot.FindJoint(config.left_finger_joint);
  const JointDesc* right = robot.FindJoint(config.right_finger_joint);
  if (left == nullptr || right == nullptr) {
    throw std::runtime_error(robot.source + ": gripper needs joints '" + config.left_finger_joint + "' and '" +
                             config.right_finger_joint + "'");
  }
  ContactMaterial pads;
  pads.friction = config.gripper.pad_friction;
  pads.spinning_friction = config.gripper.pad_spinning_friction;
  return {{left->child, pads}, {right->child, pads}};
}

ParallelGripper::ParallelGripper(World* world, const MultiBodyHandle& handle, const RobotConfig& config)
    : world_(world), handle_(handle) {
  left_link_ = handle.LinkIndexOfJoint(config.left_finger_joint);
  right_link_ = handle.LinkIndexOfJoint(config.right_finger_joint);
  const double stroke = handle.joint_upper[left_link_] + handle.joint_upper[right_link_];
  if (std::abs(stroke - config.gripper.stroke_m) > 1e-6) {
    throw std::runtime_error("the gripper URDF's finger limits open " + std::to_string(stroke) +
                             " m, but gripper.stroke_m is " + std::to_string(config.gripper.stroke_m) + " m");
  }
  ResetOpen();
  motor_ = world->AddJointMotor(handle, left_link_, JointMotorConfig{});
  Command(config.gripper.open_speed_mps, config.gripper.force_limit_n);
  for (int b = 0; b < static_cast<int>(handle.link_bodies.size()); ++b) {
    const BodyId body = handle.link_bodies[b];
    if (body == BodyId{}) continue;
    const int link = b - 1;
    (link == left_link_ || link == right_link_ ? fingers_ : non_fingers_).push_back(body);
  }
}

void ParallelGripper::ResetOpen() {
  btMultiBody* mb = handle_.multibody;
  for (const int link : {left_link_, right_link_}) {
    mb->setJointPos(link, static_cast<btScalar>(handle_.joint_upper[link]));
    mb->setJointVel(link, 0);
  }
}

void ParallelGripper::Command(double speed_mps, double force_limit_n) {
  // One actuator drives the left finger; the gear makes the right one follow, so the actuator
  // must push twice the per-pad force: it balances both pads' reactions.
  world_->SetMotorVelocityTarget(motor_, speed_mps, 1.0);
  world_->SetMotorMaxForce(motor_, 2.0 * force_limit_n);
}

double ParallelGripper::Force() const { return 0.5 * world_->MotorForce(motor_); }

double ParallelGripper::Opening() const {
  return handle_.multibody->getJointPos(left_link_) + handle_.multibody->getJointPos(right_link_);
}

double ParallelGripper::OpeningRate() const {
  return handle_.multibody->getJointVel(left_link_) + handle_.multibody->getJointVel(right_link_);
}

double ParallelGripper::FingerAsymmetry() const {
  return handle_.multibody->getJointPos(left_link_) - handle_.multibody->getJointPos(right_link_);
}

}  // namespace nasgrasp
