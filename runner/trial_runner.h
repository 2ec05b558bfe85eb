#pragma once
// One experiment trial: place the object and let it settle, render RGB-D from the experiment's
// camera (sensor noise drawn from the trial's seed), run the detector, turn its best grasp into a
// top-down grasp in W through the camera model, run the grasp sequence, record what happened.
// A trial's outcome depends only on the experiment and its index.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"
#include "runner/detector.h"
#include "runner/pixel_grasp_command.h"

namespace nasgrasp {

struct TrialSpec {
  int index = 0;
  int detector = 0, object = 0, pose = 0;  ///< indices into the experiment
  std::uint64_t seed = 0;                  ///< from (experiment seed, index)
};

/// Every trial in index order: for each object, each pose, each detector.
std::vector<TrialSpec> PlanTrials(const Experiment& experiment);

struct TrialRecord {
  int index = 0;
  std::uint64_t seed = 0;
  std::string detector, object;
  ObjectPose pose;
  bool detected = false;
  PixelGrasp grasp;         ///< the executed grasp in image pixels (when detected)
  GraspCommand command;     ///< ... and in W
  bool success = false;
  std::string reason = "none", detail;
  double lift_m = 0.0, peak_force_n = 0.0;
  double detect_s = 0.0, trial_s = 0.0;  ///< wall times (not part of the outcome)
};

/// The CSV header and one row (the detail is last; commas in it become semicolons).
std::string TrialCsvHeader();
std::string TrialCsvRow(const TrialRecord& record);
/// @throws std::runtime_error naming `where` for a malformed row.
TrialRecord ParseTrialCsvRow(const std::string& line, const std::string& where);

/// Per-process state a worker reuses across trials: its renderer and detectors.
class TrialWorker {
 public:
  explicit TrialWorker(const Experiment& experiment);
  ~TrialWorker();
  /// Never throws for a failure inside the physics or the detector: those become the record's
  /// reason. `strip_dir`: the folder for the trial's image strip ("" = none); written when the
  /// experiment's outputs ask for it.
  TrialRecord Run(const TrialSpec& spec, const std::string& strip_dir);

 private:
  const Experiment& experiment_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<std::unique_ptr<Detector>> detectors_;  ///< null for `hint`
  PixelGraspConfig pixel_grasp_;
};

}  // namespace nasgrasp
