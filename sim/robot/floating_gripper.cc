#include "sim/robot/floating_gripper.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "common/text_format.h"
#include "common/source_root.h"
#include "sim/robot/trajectory.h"
#include "sim/robot/urdf_parser.h"

namespace nasgrasp {
namespace {

const char* const kGantryJoints[4] = {"gantry_x_joint", "gantry_y_joint", "gantry_z_joint", "gantry_yaw_joint"};
const char* const kGantryLinks[5] = {"gantry_base", "gantry_x", "gantry_y", "gantry_z", "gantry_yaw"};
constexpr double kTravelM = 2.0;  // each prismatic joint: -kTravelM .. kTravelM
constexpr double kCarriageMassKg = 0.5;
// The gantry's base and carriages stand this high above the TCP, each with a 1 cm ball that never
// touches anything: Bullet solves a multibody's motors only in the islands of links that have a
// collider, so carriages without one would not be driven.
constexpr double kGantryHeightM = 1.5;
constexpr double kCarriageForceN = 2000.0, kCarriageTorqueNm = 200.0, kCarriageSpeed = 2.0;

// The pose of `link` in the description's root frame, through fixed joints only.
Eigen::Isometry3d FixedPoseInRoot(const RobotDescription& robot, const std::string& link) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::string current = link;
  while (current != robot.Root().name) {
    const JointDesc* parent = nullptr;
    for (const auto& joint : robot.joints) {
      if (joint.child == current) parent = &joint;
    }
    if (parent == nullptr || parent->type != JointType::kFixed) {
      throw std::runtime_error(robot.source + ": link '" + link + "' must be fixed to the gripper's root link");
    }
    X = parent->X_PJ * X;
    current = parent->parent;
  }
  return X;
}

RobotDescription GantryWithGripper(const RobotDescription& gripper, const RobotConfig& config) {
  RobotDescription gantry;
  gantry.name = "floating_gripper";
  gantry.source = gripper.source;
  for (int i = 0; i < 5; ++i) {
    LinkDesc link;
    link.name = kGantryLinks[i];
    link.mass = i == 0 ? 0.0 : kCarriageMassKg;
    link.inertia_diag = Eigen::Vector3d::Constant(i == 0 ? 0.0 : 1e-3);
    if (i < 4) {
      ShapeDesc ball;
      ball.kind = ShapeDesc::Kind::kSphere;
      ball.radius = 0.01;
      link.collisions.push_back(ball);
    }
    gantry.links.push_back(link);
  }
  for (int i = 0; i < 4; ++i) {
    JointDesc joint;
    joint.name = kGantryJoints[i];
    joint.type = i < 3 ? JointType::kPrismatic : JointType::kRevolute;
    joint.parent = kGantryLinks[i];
    joint.child = kGantryLinks[i + 1];
    joint.axis_J = i < 3 ? Eigen::Vector3d::Unit(i) : Eigen::Vector3d::UnitZ();
    joint.lower = i < 3 ? -kTravelM : -2.0 * M_PI;
    joint.upper = i < 3 ? kTravelM : 2.0 * M_PI;
    joint.effort = i < 3 ? kCarriageForceN : kCarriageTorqueNm;  // Bullet's joint limits; the motors' are GantryConfig's
    joint.velocity = kCarriageSpeed;
    gantry.joints.push_back(joint);
  }
  // The TCP hangs kGantryHeightM below the yaw carriage, pointing down, closing along X at yaw 0.
  const Eigen::Isometry3d X_GT = FixedPoseInRoot(gripper, config.tcp_link);
  gantry.Attach(gripper, kGantryLinks[4],
                TopDownPose(Eigen::Vector3d(0.0, 0.0, -kGantryHeightM), 0.0) * X_GT.inverse(), "gripper_mount");
  return gantry;
}

}  // namespace

std::shared_ptr<const RobotDescription> LoadFloatingGripper(const RobotConfig& config) {
  const std::string path =
      config.gripper_urdf.empty() ? DataPath("robots/gripper/parallel_gripper.urdf") : config.gripper_urdf;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const RobotDescription>> cache;
  const std::string key = path + "|" + config.tcp_link;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  auto robot = std::make_shared<RobotDescription>(GantryWithGripper(ParseUrdfFile(path), config));
  cache[key] = robot;
  return robot;
}

FloatingGripper::FloatingGripper(World* world, const RobotConfig& config, const GantryConfig& gantry,
                                 const Eigen::Isometry3d& X_WT)
    : world_(world), config_(config), gantry_(gantry) {
  const auto& g = config.gripper;
  if (!(g.force_limit_n > 0.0 && g.force_limit_n <= 250.0)) {
    throw std::invalid_argument("gripper force_limit_n must be in (0, 250] N, got " + std::to_string(g.force_limit_n));
  }
  const auto description = LoadFloatingGripper(config);
  handle_ = &world->AddMultiBody(*description, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, kGantryHeightM)), true,
                                 ParallelGripper::LinkMaterial(config),
                                 ParallelGripper::PadMaterials(*description, config));
  for (int i = 0; i < 4; ++i) links_[i] = handle_->LinkIndexOfJoint(kGantryJoints[i]);
  const auto* tcp = handle_->FindLinkFrame(config.tcp_link);
  if (tcp == nullptr) throw std::runtime_error(description->source + ": no link '" + config.tcp_link + "'");
  tcp_frame_ = *tcp;
  q_ref_ = GantryValues(X_WT);
  for (int i = 0; i < 4; ++i) {
    JointMotorConfig motor;
    motor.max_force_n = i < 3 ? gantry.max_force_n : gantry.max_torque_nm;
    motor.erp = 1.0;
    motors_[i] = world->AddJointMotor(*handle_, links_[i], motor);
  }
  gripper_ = std::make_unique<ParallelGripper>(world, *handle_, config);
  Reset(X_WT);
}

Eigen::Vector4d FloatingGripper::GantryValues(const Eigen::Isometry3d& X_WT) {
  const Eigen::Vector3d closing = X_WT.linear().col(1);  // Y of T: the closing direction
  const Eigen::Vector3d p = X_WT.translation();
  return Eigen::Vector4d(p.x(), p.y(), p.z(), std::atan2(closing.y(), closing.x()));
}

void FloatingGripper::Drive(const Eigen::Vector4d& q, const Eigen::Vector4d& qd) {
  for (int i = 0; i < 4; ++i) {
    world_->SetMotorPositionTarget(motors_[i], q[i], gantry_.control.position_gain);
    world_->SetMotorVelocityTarget(motors_[i], qd[i], gantry_.control.velocity_gain);
  }
}

void FloatingGripper::Reset(const Eigen::Isometry3d& X_WT) {
  q_ref_ = GantryValues(X_WT);
  btMultiBody* mb = handle_->multibody;
  for (int i = 0; i < 4; ++i) {
    mb->setJointPos(links_[i], static_cast<btScalar>(q_ref_[i]));
    mb->setJointVel(links_[i], 0);
  }
  gripper_->ResetOpen();
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb->forwardKinematics(scratch_q, scratch_m);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  Drive(q_ref_, Eigen::Vector4d::Zero());
}

Eigen::Isometry3d FloatingGripper::X_WT() const { return world_->LinkPose(*handle_, tcp_frame_); }

std::optional<std::string> FloatingGripper::Plan(const GraspPoses& poses) {
  for (const Eigen::Isometry3d* X : {&poses.pre, &poses.grasp, &poses.lift}) {
    const Eigen::Vector3d p = X->translation();
    if (p.cwiseAbs().maxCoeff() > kTravelM) {
      return "the TCP at (" + FormatFixed(p.x()) + ", " + FormatFixed(p.y()) + ", " + FormatFixed(p.z()) +
             ") m is outside the gantry's travel";
    }
  }
  return std::nullopt;
}

void FloatingGripper::MoveToPreGrasp(const GraspPoses& poses, const std::function<void()>&) { Reset(poses.pre); }

std::optional<std::string> FloatingGripper::CommandTcp(const Eigen::Isometry3d& X_WT_ref, double dt) {
  Eigen::Vector4d q = GantryValues(X_WT_ref);
  q[3] = q_ref_[3] + std::remainder(q[3] - q_ref_[3], 2.0 * M_PI);  // no turn the long way round
  Drive(q, (q - q_ref_) / dt);
  q_ref_ = q;
  return std::nullopt;
}

void FloatingGripper::HoldTcp() { Drive(q_ref_, Eigen::Vector4d::Zero()); }

}  // namespace nasgrasp
