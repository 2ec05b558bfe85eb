#include "sim/robot/robot.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "sim/physics/bullet_conversions.h"
#include "sim/robot/parallel_gripper.h"
#include "common/source_root.h"
#include "sim/robot/urdf_parser.h"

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
  handle_ = &world->AddMultiBody(*description, Eigen::Isometry3d::Identity(), true,
                                 ParallelGripper::LinkMaterial(config),
                                 ParallelGripper::PadMaterials(*description, config));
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

  // Start: arm at q_initial held by its motors, then the gripper fully open with its actuator.
  for (int i = 0; i < 6; ++i) mb->setJointPos(arm_links_[i], static_cast<btScalar>(q_initial[i]));
  AddArmMotors(q_initial);
  gripper_ = std::make_unique<ParallelGripper>(world, *handle_, config);
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb->forwardKinematics(scratch_q, scratch_m);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

void Robot::AddArmMotors(const JointVector& q_initial) {
  for (int i = 0; i < 6; ++i) {
    JointMotorConfig motor;
    motor.max_force_n = effort_limits_[i];
    motor.erp = 1.0;
    motor.max_speed = velocity_limits_[i];  // the velocity target never exceeds the joint's limit
    arm_motors_[i] = world_->AddJointMotor(*handle_, arm_links_[i], motor);
    world_->SetMotorPositionTarget(arm_motors_[i], q_initial[i], config_.arm.position_gain);
    world_->SetMotorVelocityTarget(arm_motors_[i], 0.0, config_.arm.velocity_gain);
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

Eigen::Isometry3d Robot::X_WF() const { return world_->LinkPose(*handle_, flange_frame_); }

Eigen::Isometry3d Robot::X_WT() const { return world_->LinkPose(*handle_, tcp_frame_); }

}  // namespace nasgrasp
