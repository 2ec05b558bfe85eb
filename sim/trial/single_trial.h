#pragma once
// One grasp trial from scratch: a fresh world, the robot at home, one primitive object settled on
// the table, then the grasp sequence. A fresh world per trial keeps trials reproducible.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sim/robot/grasp_executor.h"
#include "sim/physics/primitive_object.h"
#include "sim/trial/scene_object.h"
#include "sim/robot/robot.h"
#include "sim/physics/world.h"

namespace nasgrasp {

struct TrialConfig {
  WorldConfig world;
  RobotConfig robot;
  GraspSequenceConfig sequence;
  double settle_time_s = 0.2;  ///< the object settles at most this long before the robot moves
  /// A rigid object whose bodies all move slower than this [m/s] for rest_steps steps in a row
  /// has settled: it then sleeps until the gripper comes near (World::PutToSleep;
  /// docs/physics.md, setting 12). 0: it settles for settle_time_s and never sleeps.
  double sleep_below_mps = 1e-3;
  int rest_steps = 12;
};

/// Where the object goes: (x, y) [m] and yaw [rad], plus optional Gaussian placement noise drawn
/// from `seed` (standard deviations in m and rad; 0 = exactly where asked).
struct ObjectPlacement {
  double x = 0.5, y = 0.0, yaw = 0.0;
  double noise_xy_m = 0.0;
  double noise_yaw_rad = 0.0;
  std::uint64_t seed = 0;
};

struct TrialResult {
  GraspResult grasp;
  Eigen::Vector3d p_WO_rest = Eigen::Vector3d::Zero();  ///< object position after settling
  double object_yaw_rest = 0.0;
  Eigen::Isometry3d X_WO_rest = Eigen::Isometry3d::Identity();  ///< object frame after settling
  Eigen::Vector3d p_WO_final = Eigen::Vector3d::Zero();  ///< object position at the end
  double object_tilt_final_rad = 0.0;  ///< angle between the object's Z and W's Z at the end
  GraspCommand command;                ///< the grasp that was executed
  int settle_steps = 0;                ///< steps before the grasp (TrialScene::settle_steps)
};

/// A trial's world before the grasp: the robot at home and the object settled where the
/// placement (and its noise, drawn from its seed) puts it. The same config and placement always
/// give the same scene, so a scene can be rebuilt to try another grasp on it.
struct TrialScene {
  std::unique_ptr<World> world;
  std::unique_ptr<Robot> robot;
  PlacedObject placed;
  Eigen::Isometry3d X_WO_rest = Eigen::Isometry3d::Identity();  ///< object frame after settling
  int settle_steps = 0;                ///< how many steps the object took to settle
  std::optional<std::string> problem;  ///< the physics went wrong while settling
};

/// Where the placement puts the object: (x, y, yaw) with its noise drawn from its seed.
Eigen::Vector3d DrawPlacement(const ObjectPlacement& placement);

/// Fills a result's rest pose fields from the settled object frame.
void RecordRestPose(const Eigen::Isometry3d& X_WO_rest, TrialResult* result);
/// Fills a result's final pose fields, unless the physics blew up.
void RecordFinalPose(const Eigen::Isometry3d& X_WO_final, TrialResult* result);

/// @throws std::invalid_argument / std::runtime_error for bad settings or robot files.
TrialScene SetUpTrialScene(const TrialConfig& config, const ObjectSpec& object,
                           const ObjectPlacement& placement);

/// Runs the grasp in a scene from SetUpTrialScene and fills the result.
TrialResult GraspInScene(const TrialConfig& config, TrialScene* scene, const GraspCommand& command);

/// @throws std::invalid_argument / std::runtime_error for bad settings or robot files.
/// Without a command, the object's hand-picked grasp (ObjectSpec::grasp_hint) at its settled pose.
TrialResult RunTrial(const TrialConfig& config, const ObjectSpec& object,
                     const ObjectPlacement& placement, std::optional<GraspCommand> command);

/// RunTrial for a primitive object.
TrialResult RunPrimitiveTrial(const TrialConfig& config, const PrimitiveObjectSpec& object,
                              const ObjectPlacement& placement, const GraspCommand& command);

}  // namespace nasgrasp
