#pragma once
// One experiment trial: place the object and let it settle, render RGB-D from the experiment's
// camera (sensor noise drawn from the trial's seed), run the detector, turn its best grasp into a
// top-down grasp in W through the camera model, run the grasp sequence, record what happened.
// A trial's outcome depends only on the experiment and its index.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"
#include "runner/trials/detector.h"
#include "runner/trials/pixel_grasp_command.h"
#include "runner/trials/trial_record.h"

namespace nasgrasp {

struct TrialSpec {
  int index = 0;
  int detector = 0, object = 0, pose = 0;  ///< indices into the experiment
  std::uint64_t seed = 0;                  ///< from (experiment seed, index)
};

/// The mask values of the robot's bodies: every body of `world` but the table and `objects`.
std::set<int> RobotMaskIds(const World& world, const std::vector<BodyId>& objects);

/// Every trial in index order: for each object, each pose, each detector.
std::vector<TrialSpec> PlanTrials(const Experiment& experiment);

/// Per-process state a worker reuses across trials: its renderer and detectors.
class TrialWorker {
 public:
  explicit TrialWorker(const Experiment& experiment);
  ~TrialWorker();
  /// Never throws for a failure inside the physics or the detector: those become the record's
  /// reason. @throws std::runtime_error when the strip or a command detector's frame files
  /// cannot be written (a full disk). `strip_dir`: the folder for the trial's image strip ("" = none); written when the
  /// experiment's outputs ask for it.
  TrialRecord Run(const TrialSpec& spec, const std::string& strip_dir);

  /// The experiment's camera frame of `world`: rendered, colour and depth noise drawn from
  /// `seed`, and (camera.self_filter) the pixels of `robot_ids` without depth.
  void See(const World& world, const Appearance& appearance, const std::set<int>& robot_ids, std::uint64_t seed,
           RgbdFrame* frame);
  /// Detector `d`'s best grasp in `frame`, planned into a command (the experiment's planning or
  /// the detector's `planner:`): nothing, with the reason in r->detail, when there is none.
  /// Fills r->grasp and r->detect_s. Not for `hint`. @throws what Run throws.
  std::optional<GraspCommand> DetectGrasp(int d, const RgbdFrame& frame, bool want_cam, Detection* detection,
                                          TrialRecord* r);
  const CameraConfig& camera() const { return camera_; }
  /// Detector `d` (null for `hint`).
  Detector* detector(int d) { return detectors_[d].get(); }

 private:
  /// The grasp to execute: the detector's best (or the hand-picked one for `hint`); nothing, with
  /// the reason in r->detail, when there is none.
  std::optional<GraspCommand> ChooseGrasp(const TrialSpec& spec, const ObjectSpec& object, const TrialScene& scene,
                                          const RgbdFrame& frame, bool want_cam, Detection* detection,
                                          TrialRecord* r);

  const Experiment& experiment_;
  CameraConfig camera_;  ///< the experiment's camera, its pose resolved: what detection and planning believe
  Eigen::Isometry3d X_WC_true_;  ///< where the frames are rendered from (camera.pose_error_*)
  std::unique_ptr<Renderer> renderer_;
  std::vector<std::unique_ptr<Detector>> detectors_;  ///< null for `hint`
  /// The experiment's objects, resolved once by objects/ (catalogue entry, primitive or mesh
  /// file, loaded and validated): sim/ gets a finished ObjectSpec, and no trial reloads a mesh.
  std::vector<ObjectSpec> objects_;
};

}  // namespace nasgrasp
