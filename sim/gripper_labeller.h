#pragma once
// The dataset's grasp labeller: a candidate grasp executed by the trials' gripper on a floating
// gantry (sim/floating_gripper.h) instead of the UR5. The gripper starts a few cm above the grasp,
// turned and open, descends, closes at the force limit until the fingers stall, lifts, holds and
// shakes, through the trials' own sequence (ExecuteGraspWith), so outcomes and reasons are the
// trials' vocabulary. The object settles once, as in the trial; each candidate then gets a world
// of its own, rebuilt with the object at its settled pose at rest. Bullet keeps contact caches
// and warm-start impulses that a reset would not clear: rebuilding makes every label independent
// of the candidates before it (about 0.3 ms).

#include <memory>
#include <optional>
#include <string>

#include "sim/floating_gripper.h"
#include "sim/single_trial.h"

namespace nasgrasp {

struct LabellerConfig {
  WorldConfig world;
  RobotConfig robot;              ///< the trials' gripper: URDF, pads, force limit
  GantryConfig gantry;
  GraspSequenceConfig sequence;   ///< approach from 6 cm, lift 10 cm, hold 0.5 s with a shake
  double settle_time_s = TrialConfig{}.settle_time_s;
  /// Where the gripper waits while the object settles (sequence.home_p_WT: out of the default
  /// camera's view), and where a candidate starts: sequence.approach_height_m above its grasp.
  LabellerConfig();
};

class GripperLabeller {
 public:
  /// Settles the object once where the placement puts it, with the gripper parked above.
  GripperLabeller(const LabellerConfig& config, const ObjectSpec& object, const ObjectPlacement& placement);

  /// Runs one candidate in a world of its own, the object put at its settled pose at rest (a
  /// soft object settles again). Physical failures (a blow-up too) are results.
  /// @throws std::invalid_argument for a non-finite command.
  TrialResult Label(const GraspCommand& command) const;

  const LabellerConfig& config() const { return config_; }
  /// The object frame after settling.
  const Eigen::Isometry3d& X_WO_rest() const { return X_WO_rest_; }
  /// Set when the physics went wrong while the object settled: every label is then `unstable`.
  const std::optional<std::string>& problem() const { return problem_; }

  /// The world the object settled in, gripper parked (to render the scene; no labels use it).
  World* settled_world() const { return settled_.world.get(); }
  const PlacedObject& settled_object() const { return settled_.placed; }

 private:
  /// A world with the gripper parked and the object placed; settled when `settle` is set.
  struct Scene {
    std::unique_ptr<World> world;
    std::unique_ptr<FloatingGripper> gripper;
    PlacedObject placed;
  };
  std::optional<std::string> BuildScene(Scene* scene, bool settle) const;

  LabellerConfig config_;
  ObjectSpec object_;
  ObjectPlacement placement_;
  std::vector<Eigen::Isometry3d> rest_poses_;  ///< of the object's rigid bodies after settling
  Eigen::Isometry3d X_WO_rest_ = Eigen::Isometry3d::Identity();
  std::optional<std::string> problem_;
  Scene settled_;
};

}  // namespace nasgrasp
