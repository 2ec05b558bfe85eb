#include "sim/trial/gripper_labeller.h"

#include <cmath>
#include <stdexcept>

#include "sim/robot/trajectory.h"

namespace nasgrasp {

LabellerConfig::LabellerConfig() {
  // Shorter than a trial where the agreement with the full trial allows it (docs/dataset.md):
  // from 5 cm above the grasp (not 25 cm), lift 6 cm at 0.6 m/s, hold 0.1 s shaking, close at
  // 0.25 m/s. The trials' 0.1 s pause before closing stays: without it the agreement fell from
  // 0.905 to 0.891 on the same 560 candidates. The physics is the trials' (a solver stopped at
  // 80 iterations let light objects squeezed hard slip out, docs/physics.md), except when the
  // solver stops: a gripped light object's spinning and rolling rows count as
  // contact speeds (setting 14; 1.2x faster, agreement 0.9175 -> 0.925).
  sequence.approach_height_m = 0.05;
  sequence.lift_height_m = 0.06;
  sequence.lift_speed_mps = 0.6;
  sequence.hold_time_s = 0.1;
  sequence.shake_amplitude_m = 0.01;
  sequence.shake_frequency_hz = 4.0;
  // Faster than a Robotiq 2F-85 closes (0.15 m/s; the trials: 0.08), at the same force limit;
  // the pads overshoot it as they strike a rigid object (50 N on a 5 cm cube, per pad).
  robot.gripper.close_speed_mps = 0.25;
  // The close ends once the fingers' mean speed over the trials' 12 steps is below 2 mm/s; the
  // trials want every one of the 12 below it. While the squeeze builds, the fingers' speed
  // flickers around that threshold and each flicker restarted the trials' count at the most
  // expensive steps of the attempt (labeller_bench's closes: 462 restarts, 5,003 steps).
  // With the hold and closing speed above: labeller_bench 77.4 / 78.0 -> 103
  // attempts/s (8.3x -> 11.2x the trial), agreement 0.925 -> 0.92625 (docs/dataset_speed.md).
  robot.gripper.stall_on_mean_speed = true;
  world.angular_residual_lever_m = 0.01;
}

bool GripperLabeller::soft() const {
  for (const auto& o : objects_) {
    if (o.spec.soft) return true;
  }
  return false;
}

std::optional<std::string> GripperLabeller::BuildScene(Scene* scene, bool settle) const {
  WorldConfig world_config = config_.world;
  for (const auto& o : objects_) world_config = WorldConfigFor(o.spec, world_config);
  scene->world = std::make_unique<World>(world_config);
  World* world = scene->world.get();
  scene->gripper = std::make_unique<FloatingGripper>(world, config_.robot, config_.gantry,
                                                     TopDownPose(config_.park_p_WT, 0.0));
  bool drops = false;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const LabelledObject& o = objects_[i];
    const Eigen::Vector3d xy_yaw = DrawPlacement(o.placement);
    scene->placed.push_back(PlaceObject(world, o.spec, xy_yaw[0], xy_yaw[1], xy_yaw[2]));
    const PlacedObject& placed = scene->placed.back();
    if (!settle) {
      for (std::size_t b = 0; b < rest_poses_[i].size(); ++b) world->SetRigidBodyPose(placed.body_ids[b], rest_poses_[i][b]);
    } else if (o.drop_height_m > 0.0 && !o.spec.soft) {
      drops = true;
      for (const BodyId id : placed.body_ids) {
        Eigen::Isometry3d X = world->RigidBodyPose(id);
        X.translation().z() += o.drop_height_m;
        world->SetRigidBodyPose(id, X);
      }
    }
  }
  if (!settle) return std::nullopt;
  const double settle_s = drops ? config_.pile_settle_time_s : config_.settle_time_s;
  const int settle_steps = static_cast<int>(std::ceil(settle_s / world->time_step_s()));
  for (int k = 0; k < settle_steps; ++k) {
    scene->gripper->HoldTcp();
    if (auto problem = world->Step()) return "simulation unstable while the objects settled: " + *problem;
  }
  return std::nullopt;
}

GripperLabeller::GripperLabeller(const LabellerConfig& config, std::vector<LabelledObject> objects)
    : config_(config), objects_(std::move(objects)) {
  if (objects_.empty()) throw std::invalid_argument("a labelling scene needs at least one object");
  problem_ = BuildScene(&settled_, true);
  for (const PlacedObject& placed : settled_.placed) {
    X_WO_rest_.push_back(problem_ ? Eigen::Isometry3d::Identity() : placed.X_WO());
    std::vector<Eigen::Isometry3d> poses;
    // Soft bodies have no pose to restore: a scene with one settles again per candidate.
    if (!problem_ && !soft()) {
      for (const BodyId id : placed.body_ids) poses.push_back(settled_.world->RigidBodyPose(id));
    }
    rest_poses_.push_back(poses);
  }
}

GripperLabeller::GripperLabeller(const LabellerConfig& config, const ObjectSpec& object,
                                 const ObjectPlacement& placement)
    : GripperLabeller(config, std::vector<LabelledObject>{{object, placement, 0.0}}) {}

TrialResult GripperLabeller::Label(const GraspCommand& command, int target) const {
  return Label(command, target, config_.sequence);
}

TrialResult GripperLabeller::Label(const GraspCommand& command, int target, const GraspSequenceConfig& sequence) const {
  if (target < 0 || target >= object_count()) {
    throw std::invalid_argument("label target " + std::to_string(target) + " is not one of the scene's " +
                                std::to_string(object_count()) + " objects");
  }
  TrialResult result;
  result.command = command;
  RecordRestPose(X_WO_rest_[target], &result);
  Scene scene;
  std::optional<std::string> problem = problem_;
  if (!problem) problem = BuildScene(&scene, soft());
  if (problem) {
    result.grasp.reason = FailureReason::kUnstable;
    result.grasp.detail = *problem;
    return result;
  }
  const PlacedObject& aimed = scene.placed[target];
  result.grasp = ExecuteGraspWith(scene.world.get(), scene.gripper.get(), aimed.target, command, sequence);
  RecordFinalPose(aimed.X_WO(), &result);
  return result;
}

}  // namespace nasgrasp
