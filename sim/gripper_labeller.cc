#include "sim/gripper_labeller.h"

#include <cmath>

#include "sim/trajectory.h"

namespace nasgrasp {

LabellerConfig::LabellerConfig() {
  sequence.approach_height_m = 0.05;
  sequence.settle_time_s = 0.02;
  sequence.lift_height_m = 0.06;
  sequence.lift_speed_mps = 0.6;
  sequence.hold_time_s = 0.25;
  sequence.shake_amplitude_m = 0.01;
  sequence.shake_frequency_hz = 4.0;
}

std::optional<std::string> GripperLabeller::BuildScene(Scene* scene, bool settle) const {
  scene->world = std::make_unique<World>(WorldConfigFor(object_, config_.world));
  scene->gripper = std::make_unique<FloatingGripper>(scene->world.get(), config_.robot, config_.gantry,
                                                     TopDownPose(config_.sequence.home_p_WT, 0.0));
  const Eigen::Vector3d xy_yaw = DrawPlacement(placement_);
  scene->placed = PlaceObject(scene->world.get(), object_, xy_yaw[0], xy_yaw[1], xy_yaw[2]);
  if (!settle) {
    for (std::size_t i = 0; i < rest_poses_.size(); ++i) {
      scene->world->SetRigidBodyPose(scene->placed.body_ids[i], rest_poses_[i]);
    }
    return std::nullopt;
  }
  const int settle_steps = static_cast<int>(std::ceil(config_.settle_time_s / scene->world->time_step_s()));
  for (int k = 0; k < settle_steps; ++k) {
    scene->gripper->HoldTcp();
    if (auto problem = scene->world->Step()) return "simulation unstable while the object settled: " + *problem;
  }
  return std::nullopt;
}

GripperLabeller::GripperLabeller(const LabellerConfig& config, const ObjectSpec& object,
                                 const ObjectPlacement& placement)
    : config_(config), object_(object), placement_(placement) {
  problem_ = BuildScene(&settled_, true);
  if (problem_) return;
  X_WO_rest_ = settled_.placed.X_WO();
  if (object.soft) return;  // soft bodies have no pose to restore: they settle per candidate
  for (const BodyId id : settled_.placed.body_ids) rest_poses_.push_back(settled_.world->RigidBodyPose(id));
}

TrialResult GripperLabeller::Label(const GraspCommand& command) const {
  TrialResult result;
  result.command = command;
  RecordRestPose(X_WO_rest_, &result);
  Scene scene;
  std::optional<std::string> problem = problem_;
  if (!problem) problem = BuildScene(&scene, object_.soft.has_value());
  if (problem) {
    result.grasp.reason = FailureReason::kUnstable;
    result.grasp.detail = *problem;
    return result;
  }
  result.grasp = ExecuteGraspWith(scene.world.get(), scene.gripper.get(), scene.placed.target, command,
                                  config_.sequence);
  RecordFinalPose(scene.placed.X_WO(), &result);
  return result;
}

}  // namespace nasgrasp
