#pragma once
// Whether a detector's score predicts its success, for a run folder: per detector the
// calibration of common/calibration.h in summary.json, a reliability diagram beside the
// confusion matrix, and a table in report.html. Only trials with an executed grasp and a score
// count: the hand-picked grasps and command replies without `quality` have none.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/trials/trial_record.h"

namespace nasgrasp {

/// {"scored_trials", "ece", "auroc", "bins": [...], "selective": [...]} of one detector's trials
/// (NaN figures are written as null).
nlohmann::json CalibrationJson(const std::vector<TrialRecord>& trials);

/// Writes DIR/calibration_<detector>.png (success rate per score bin against the bins' mean
/// score, with the diagonal of a calibrated score) and returns its file name; "" when the
/// detector scored no executed grasp. @throws std::runtime_error naming a file it cannot write.
std::string WriteReliabilityDiagram(const std::string& dir, const std::string& detector,
                                    const std::vector<TrialRecord>& trials);

/// report.html's section: a row per detector (scored trials, ECE, AUROC, success when the lowest
/// 20 % are skipped) and the diagrams in `images`.
std::string CalibrationHtml(const nlohmann::json& summary, const std::vector<std::string>& images);

}  // namespace nasgrasp
