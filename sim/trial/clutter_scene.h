#pragma once
// Clutter on the table for the clutter-removal benchmark (VGN's and GIGA's `pile` and `packed`
// scenarios, adapted to this robot): the scene drawn from a seed, the objects settled, one grasp
// executed with the paper's sequence among all of them and judged (exactly one object lifted and
// held), and what is left. Every attempt gets a world of its own, rebuilt from the rigid poses the
// last one ended with, so Bullet's contact caches never carry from one attempt to the next (as the
// labeller does, sim/trial/gripper_labeller.h), and the robot starts each attempt at home.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/field_checks.h"
#include "sim/trial/scene_object.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {

/// The scenario: where the workspace is, how many objects, how they are put down.
struct ClutterSceneConfig {
  std::string kind = "pile";          ///< pile | packed
  Eigen::Vector2d centre{0.5, 0.0};   ///< the workspace's centre on the table, in W [m]
  double workspace_m = 0.30;          ///< side of the square workspace [m]
  int objects = 5;                    ///< objects drawn (packed: at most this many placed)
  std::vector<double> scale{0.9, 1.1};  ///< each object scaled by a factor drawn from this range
  /// pile: each object is released at a random orientation with its centre this high [m], inside
  /// a temporary box of walls this high around the workspace, and settles before the next one.
  double drop_height_m = 0.20;
  double box_height_m = 0.12;
  double drop_settle_s = 0.6;         ///< pile: longest settling of one dropped object [s]
  double settle_s = 1.0;              ///< longest settling once the box is gone / after placing [s]
  double packed_gap_m = 0.005;        ///< packed: least gap between two footprints [m]
  int packed_tries = 100;             ///< packed: random poses tried per object
  double after_grasp_settle_s = 0.5;  ///< longest settling after an attempt [s]

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("scenario", &kind, OneOfText{{"pile", "packed"}});
    a->Visit("centre", &centre);
    a->Visit("workspace_m", &workspace_m, InRange{0.1, 0.6});
    a->Visit("objects", &objects, InRange{1.0, 20.0});
    a->Visit("scale", &scale, Interval{});
    a->Require(scale.size() != 2 || scale[0] > 0.0, "scale", "factors must be positive");
    a->Visit("drop_height_m", &drop_height_m, InRange{0.02, 0.5});
    a->Visit("box_height_m", &box_height_m, InRange{0.02, 0.5});
    a->Visit("drop_settle_s", &drop_settle_s, InRange{0.0, 5.0});
    a->Visit("settle_s", &settle_s, InRange{0.0, 5.0});
    a->Visit("packed_gap_m", &packed_gap_m, InRange{0.0, 0.05});
    a->Visit("packed_tries", &packed_tries, InRange{1.0, 10000.0});
    a->Visit("after_grasp_settle_s", &after_grasp_settle_s, InRange{0.0, 5.0});
  }
};

/// One object on the table: which of the round's drawn objects, and its rigid body's pose.
struct ClutterObject {
  int item = 0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// A world with the robot at home and the objects where a ClutterObject list puts them, at rest.
struct ClutterScene {
  std::unique_ptr<World> world;
  std::unique_ptr<Robot> robot;
  std::vector<ClutterObject> objects;  ///< what is on the table, poses as built (updated by settling)
  std::vector<PlacedObject> placed;    ///< parallel to objects
  std::optional<std::string> problem;  ///< the physics went wrong while settling
};

/// Why an attempt ended the way it did, beyond the grasp sequence's own reasons.
struct ClutterAttemptResult {
  TrialResult trial;          ///< the sequence's result; success only when exactly one object was held
  std::vector<int> lifted;    ///< indices into the scene's objects held at the end (several: a double lift)
  int grasped = -1;           ///< the lifted object, else the one nearest the grasp point (scene index)
  std::vector<ClutterObject> left;  ///< what stays on the table, in the workspace, at rest poses
  int pushed_out = 0;         ///< objects that left the workspace (or the table) during the attempt
};

/// Whether a point is inside the workspace square (x, y only).
bool InWorkspace(const ClutterSceneConfig& config, const Eigen::Vector3d& p_W);

/// The round's objects, `config.objects` of them, drawn with replacement from `count` set
/// members: their set indices and scale factors, from `seed`.
struct ClutterDraw {
  std::vector<int> members;
  std::vector<double> scales;
};
ClutterDraw DrawClutterObjects(const ClutterSceneConfig& config, int count, std::uint64_t seed);

/// The objects put down as the scenario says (pile: dropped into the box, which then goes;
/// packed: upright, each where it touches nothing), settled, and only those in the workspace
/// kept. `specs` are the round's drawn objects, rigid, already scaled. Sets `problem` when the
/// physics went wrong. @throws std::invalid_argument for a soft object or a bad kind.
std::vector<ClutterObject> SetUpClutter(const ClutterSceneConfig& config, const TrialConfig& trial,
                                        const std::vector<ObjectSpec>& specs, std::uint64_t seed,
                                        std::optional<std::string>* problem);

/// `objects` settled for at most `settle_s` in a world without the robot, and only those still
/// in the workspace and on the table kept, at their poses then. Sets `problem` when the physics
/// went wrong.
std::vector<ClutterObject> SettleAndKeep(const ClutterSceneConfig& config, const TrialConfig& trial,
                                         const std::vector<ObjectSpec>& specs, const std::vector<ClutterObject>& objects,
                                         double settle_s, std::optional<std::string>* problem);

/// A world for one attempt: robot at home, `objects` at their poses, settled at most `settle_s`.
ClutterScene BuildClutterScene(const TrialConfig& trial, const std::vector<ObjectSpec>& specs,
                               const std::vector<ClutterObject>& objects, double settle_s);

/// Executes `command` among the scene's objects and judges it: success when exactly one object
/// rose and was held through the hold (several: kDoubleLift). The objects not held then settle
/// (after_grasp_settle_s) and those still in the workspace are `left`, for the next attempt's
/// BuildClutterScene; the scene is left as the attempt ended.
ClutterAttemptResult GraspInClutter(const ClutterSceneConfig& config, const TrialConfig& trial,
                                    const std::vector<ObjectSpec>& specs, ClutterScene* scene,
                                    const GraspCommand& command);

}  // namespace nasgrasp
