#include "sim/single_trial.h"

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

TrialResult RunTrial(const TrialConfig& config, const ObjectSpec& object,
                     const ObjectPlacement& placement, std::optional<GraspCommand> command) {
  World world(WorldConfigFor(object, config.world));
  Robot robot(&world, config.robot, JointVector::Zero());
  MoveToHome(&robot, config.sequence);

  std::mt19937_64 rng(placement.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double x = placement.x + placement.noise_xy_m * unit(rng);
  const double y = placement.y + placement.noise_xy_m * unit(rng);
  const double yaw = placement.yaw + placement.noise_yaw_rad * unit(rng);
  const PlacedObject placed = PlaceObject(&world, object, x, y, yaw);

  TrialResult result;
  const int settle_steps = static_cast<int>(std::ceil(config.settle_time_s / world.time_step_s()));
  for (int k = 0; k < settle_steps; ++k) {
    if (auto problem = world.Step()) {
      result.grasp.reason = FailureReason::kUnstable;
      result.grasp.detail = "simulation unstable while the object settled: " + *problem;
      return result;
    }
  }
  const Eigen::Isometry3d X_WO = placed.X_WO();
  result.X_WO_rest = X_WO;
  result.p_WO_rest = X_WO.translation();
  result.object_yaw_rest = std::atan2(X_WO.linear()(1, 0), X_WO.linear()(0, 0));

  if (!command) {
    if (!object.grasp_hint) {
      throw std::invalid_argument("object '" + object.name + "' has no hand-picked grasp: give one");
    }
    command = HintedGrasp(*object.grasp_hint, X_WO);
  }
  result.command = *command;
  result.grasp = ExecuteGrasp(&world, &robot, placed.target, *command, config.sequence);
  if (result.grasp.reason != FailureReason::kUnstable) {
    const Eigen::Isometry3d X_WO_final = placed.X_WO();
    result.p_WO_final = X_WO_final.translation();
    result.object_tilt_final_rad = std::acos(std::clamp(X_WO_final.linear()(2, 2), -1.0, 1.0));
  }
  return result;
}

}  // namespace nasgrasp
