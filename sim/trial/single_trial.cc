#include "sim/trial/single_trial.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace nasgrasp {

TrialResult RunPrimitiveTrial(const TrialConfig& config, const PrimitiveObjectSpec& object,
                              const ObjectPlacement& placement, const GraspCommand& command) {
  ObjectSpec spec;
  spec.name = "object";
  spec.category = "primitive";
  spec.primitive = object;
  return RunTrial(config, spec, placement, command);
}

Eigen::Vector3d DrawPlacement(const ObjectPlacement& placement) {
  std::mt19937_64 rng(placement.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double x = placement.x + placement.noise_xy_m * unit(rng);
  const double y = placement.y + placement.noise_xy_m * unit(rng);
  const double yaw = placement.yaw + placement.noise_yaw_rad * unit(rng);
  return Eigen::Vector3d(x, y, yaw);
}

void RecordRestPose(const Eigen::Isometry3d& X_WO_rest, TrialResult* result) {
  result->X_WO_rest = X_WO_rest;
  result->p_WO_rest = X_WO_rest.translation();
  result->object_yaw_rest = std::atan2(X_WO_rest.linear()(1, 0), X_WO_rest.linear()(0, 0));
}

void RecordFinalPose(const Eigen::Isometry3d& X_WO_final, TrialResult* result) {
  if (result->grasp.reason == FailureReason::kUnstable) return;
  result->p_WO_final = X_WO_final.translation();
  result->object_tilt_final_rad = std::acos(std::clamp(X_WO_final.linear()(2, 2), -1.0, 1.0));
}

TrialScene SetUpTrialScene(const TrialConfig& config, const ObjectSpec& object,
                           const ObjectPlacement& placement) {
  TrialScene scene;
  scene.world = std::make_unique<World>(WorldConfigFor(object, config.world));
  World* world = scene.world.get();
  scene.robot = std::make_unique<Robot>(world, config.robot, JointVector::Zero());
  const JointVector q_home = MoveToHome(scene.robot.get(), config.sequence);
  const Eigen::Vector3d xy_yaw = DrawPlacement(placement);
  scene.placed = PlaceObject(world, object, xy_yaw[0], xy_yaw[1], xy_yaw[2]);
  std::vector<BodyId> rigid;
  for (const BodyId id : scene.placed.body_ids) {
    if (!world->FindBody(id)->soft) rigid.push_back(id);
  }
  auto at_rest = [&] {
    for (const BodyId id : rigid) {
      if (!(world->RigidBodyLinearVelocity(id).norm() < config.sleep_below_mps)) return false;
    }
    return rigid.size() == scene.placed.body_ids.size();
  };
  const int settle_steps = static_cast<int>(std::ceil(config.settle_time_s / world->time_step_s()));
  for (int k = 0, resting = 0; k < settle_steps && resting < config.rest_steps; ++k) {
    scene.robot->CommandArm(q_home, JointVector::Zero());
    if (auto problem = world->Step()) {
      scene.problem = "simulation unstable while the object settled: " + *problem;
      return scene;
    }
    resting = at_rest() ? resting + 1 : 0;
    scene.settle_steps = k + 1;
  }
  if (at_rest()) {
    for (const BodyId id : rigid) world->PutToSleep(id);
  }
  scene.X_WO_rest = scene.placed.X_WO();
  return scene;
}

TrialResult GraspInScene(const TrialConfig& config, TrialScene* scene, const GraspCommand& command) {
  TrialResult result;
  RecordRestPose(scene->X_WO_rest, &result);
  result.command = command;
  result.settle_steps = scene->settle_steps;
  if (scene->problem) {
    result.grasp.reason = FailureReason::kUnstable;
    result.grasp.detail = *scene->problem;
    return result;
  }
  result.grasp = ExecuteGrasp(scene->world.get(), scene->robot.get(), scene->placed.target, command,
                              config.sequence);
  RecordFinalPose(scene->placed.X_WO(), &result);
  return result;
}

TrialResult RunTrial(const TrialConfig& config, const ObjectSpec& object,
                     const ObjectPlacement& placement, std::optional<GraspCommand> command) {
  TrialScene scene = SetUpTrialScene(config, object, placement);
  if (!command) {
    if (!object.grasp_hint) {
      throw std::invalid_argument("object '" + object.name + "' has no hand-picked grasp: give one");
    }
    command = HintedGrasp(*object.grasp_hint, scene.X_WO_rest, config.robot.gripper.stroke_m);
  }
  return GraspInScene(config, &scene, *command);
}

}  // namespace nasgrasp
