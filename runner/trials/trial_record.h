#pragma once
// What one experiment trial records, and its one field table: the trials.csv header, the writer
// and the parser all come from the same list of columns, so a column cannot be written and not
// read, or read from the wrong place.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/grasp_postprocess.h"
#include "sim/robot/grasp_executor.h"
#include "sim/robot/grasp_outcome.h"

namespace nasgrasp {

struct TrialRecord {
  int index = 0;
  std::uint64_t seed = 0;
  std::string detector, object;
  double x = 0.5, y = 0.0, yaw = 0.0;  ///< the object's pose as planned [m, m, rad]
  bool detected = false;
  /// The executed grasp in image pixels (when detected); its `quality` is the detector's score
  /// for it (trials.csv's `score`), NaN for a detector that gives none (`hint`, a command reply
  /// without `quality`).
  PixelGrasp grasp;
  GraspCommand command;     ///< ... and in W
  bool success = false;
  FailureReason reason = FailureReason::kNone;
  std::string detail;
  double lift_m = 0.0, peak_force_n = 0.0;
  double detect_s = 0.0, trial_s = 0.0;  ///< wall times (not part of the outcome)
};

/// The CSV header and one row (the detail is last; commas and newlines in it become semicolons).
std::string TrialCsvHeader();

/// Writes the header and `records` to `path` atomically (a reader sees the old file or the new).
void WriteTrialsCsv(const std::string& path, const std::vector<TrialRecord>& records);
std::string TrialCsvRow(const TrialRecord& record);
/// @throws std::runtime_error naming `where` and the column for a malformed row.
TrialRecord ParseTrialCsvRow(const std::string& line, const std::string& where);
/// The complete rows of a trials.csv (a row cut off by a kill has no newline and is dropped),
/// added to `rows` by trial index (a row already there is kept).
/// @throws std::runtime_error naming the file and line for a malformed row.
void ReadTrialRows(const std::string& path, std::map<int, TrialRecord>* rows);

}  // namespace nasgrasp
