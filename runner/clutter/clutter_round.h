#pragma once
// One clutter-removal round (docs/clutter.md): the scenario's objects drawn and put down from the
// round's seed, then see, detect, execute one grasp, judge, repeat, until the workspace is empty,
// the detector finds no grasp, max_failures attempts in a row fail or max_attempts were made.
// A round's outcome depends only on the experiment and its index: every detector faces the same
// initial scene.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"
#include "runner/clutter/clutter_record.h"
#include "runner/trials/trial_runner.h"

namespace nasgrasp {

struct ClutterRoundSpec {
  int index = 0;
  int detector = 0, seed_index = 0, round = 0;
  std::uint64_t seed = 0;  ///< from (experiment seed, seed index, round): not from the detector
};

/// Every round in index order: for each seed, each round, each detector.
std::vector<ClutterRoundSpec> PlanClutterRounds(const Experiment& experiment);

struct ClutterRoundResult {
  ClutterRoundRecord round;
  std::vector<ClutterAttemptRecord> attempts;  ///< every step, the last one possibly no_grasp
};

/// Per-process state reused across rounds: the renderer and detectors (a TrialWorker's).
class ClutterWorker {
 public:
  /// @throws std::invalid_argument for an experiment without `clutter:`.
  explicit ClutterWorker(const Experiment& experiment);
  /// Never throws for a failure inside the physics or the detector: those are recorded.
  /// @throws std::runtime_error when the strip cannot be written (a full disk) or a command
  /// detector never answered. `strip_dir`: the folder for the round's strip ("" = none).
  ClutterRoundResult Run(const ClutterRoundSpec& spec, const std::string& strip_dir);

 private:
  struct Attempt;
  Attempt RunAttempt(const ClutterRoundSpec& spec, int step, const std::vector<ObjectSpec>& specs,
                     ClutterScene* scene);

  const Experiment& experiment_;
  TrialWorker eyes_;
};

/// Why a round ends before attempt `step`, or "" to go on: "cleared" with no object left,
/// "failures" after max_failures failed attempts in a row, "attempts" after max_attempts.
/// (A detector that finds no grasp ends it with "no_grasp", a physics blow-up with "unstable".)
std::string RoundEnd(const ExperimentClutter& clutter, int objects_left, int failures_in_a_row, int step);

/// The round's objects: set members scaled by their drawn factors (catalogue scale x factor).
/// @throws std::runtime_error / std::invalid_argument naming a member that does not load.
std::vector<ObjectSpec> ResolveClutterObjects(const ExperimentClutter& clutter, const ClutterDraw& draw);

}  // namespace nasgrasp
