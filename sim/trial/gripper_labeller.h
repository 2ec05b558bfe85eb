#pragma once
// The dataset's grasp labeller: a candidate grasp executed by the trials' gripper on a floating
// gantry (sim/robot/floating_gripper.h) instead of the UR5. The gripper starts a few cm above the grasp,
// turned and open, descends, closes at the force limit until the fingers stall, lifts, holds and
// shakes, through the trials' own sequence (ExecuteGraspWith), so outcomes and reasons are the
// trials' vocabulary. The object settles once, as in the trial; each candidate then gets a world
// of its own, rebuilt with the object at its settled pose at rest. Bullet keeps contact caches
// and warm-start impulses that a reset would not clear: rebuilding makes every label independent
// of the candidates before it (about 0.3 ms).

#include <memory>
#include <optional>
#include <string>

#include "sim/robot/floating_gripper.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {

struct LabellerConfig {
  WorldConfig world;              ///< the trials' physics; angular_residual_lever_m 0.01
  RobotConfig robot;              ///< the trials' gripper: URDF, pads, force limit; closes at 0.25 m/s,
                                  ///< stalled on its mean speed over 12 steps
  GantryConfig gantry;
  /// From 5 cm above the grasp; lift 6 cm at 0.6 m/s, hold 0.1 s shaking 1 cm at 4 Hz; the
  /// trials' 0.1 s pause before closing.
  GraspSequenceConfig sequence;
  double settle_time_s = TrialConfig{}.settle_time_s;
  /// Piles: objects dropped from above their place settle this long instead.
  double pile_settle_time_s = 0.8;
  /// Where the gripper waits while the objects settle and the scene is rendered: above every
  /// camera preset's view (an oblique camera saw it at the trials' home position).
  Eigen::Vector3d park_p_WT{0.5, 0.0, 1.5};
  LabellerConfig();
};

/// One object of a labelling scene: where it goes, and how high above its resting height it is
/// released (0: put down resting; piles drop the later objects onto the earlier ones).
struct LabelledObject {
  ObjectSpec spec;
  ObjectPlacement placement;
  double drop_height_m = 0.0;
};

class GripperLabeller {
 public:
  /// Settles the objects once (in order: later ones fall onto earlier ones), the gripper parked
  /// at park_p_WT. Candidates start
  /// sequence.approach_height_m above their grasp. @throws std::invalid_argument without objects.
  GripperLabeller(const LabellerConfig& config, std::vector<LabelledObject> objects);
  /// One object put down at its placement.
  GripperLabeller(const LabellerConfig& config, const ObjectSpec& object, const ObjectPlacement& placement);

  /// Runs one candidate aimed at object `target` in a world of its own, every object put at its
  /// settled pose at rest (soft objects settle again). A success lifts the target. Physical
  /// failures (a blow-up too) are results. @throws std::invalid_argument for a non-finite
  /// command or a target out of range.
  TrialResult Label(const GraspCommand& command, int target = 0) const;
  /// The same with another sequence (a re-test preshaped to the command's width).
  TrialResult Label(const GraspCommand& command, int target, const GraspSequenceConfig& sequence) const;

  const LabellerConfig& config() const { return config_; }
  int object_count() const { return static_cast<int>(objects_.size()); }
  /// Set when the physics went wrong while the objects settled: every label is then `unstable`.
  const std::optional<std::string>& problem() const { return problem_; }

  /// The world the objects settled in, gripper parked (to render the scene; no labels use it).
  World* settled_world() const { return settled_.world.get(); }
  const PlacedObject& settled_object(int i) const { return settled_.placed.at(i); }

 private:
  struct Scene {
    std::unique_ptr<World> world;
    std::unique_ptr<FloatingGripper> gripper;
    std::vector<PlacedObject> placed;
  };
  /// The gripper parked and the objects placed; settled when `settle` is set, else put at rest_.
  std::optional<std::string> BuildScene(Scene* scene, bool settle) const;
  bool soft() const;

  LabellerConfig config_;
  std::vector<LabelledObject> objects_;
  /// Per object, the poses of its rigid bodies after settling, and its frame.
  std::vector<std::vector<Eigen::Isometry3d>> rest_poses_;
  std::vector<Eigen::Isometry3d> X_WO_rest_;
  std::optional<std::string> problem_;
  Scene settled_;
};

}  // namespace nasgrasp
