#pragma once
// What a clutter round records: a row per attempt (attempts.csv: the round, the step, how many
// objects were left, then a trial row: the grasp, the object grasped, the outcome and reason) and
// a row per round (rounds.csv: objects placed, cleared, attempts, why it ended). A round's row is
// written after its attempts, so a round counts as done exactly when its row exists.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runner/trials/trial_record.h"

namespace nasgrasp {

struct ClutterAttemptRecord {
  int round = 0;         ///< the round's index in the run
  int step = 0;          ///< 0, 1, ... within the round
  int objects_left = 0;  ///< objects in the workspace before the attempt
  int pushed_out = 0;    ///< objects that left the workspace during it
  /// The attempt as a trial: `object` is the object grasped (lifted, else the one nearest the
  /// grasp point), x, y, yaw its pose before the attempt; index = round * kMaxSteps + step.
  TrialRecord trial;

  static constexpr int kMaxSteps = 100;
};

/// Why a round ended.
inline const std::vector<std::string>& RoundEndNames() {
  static const std::vector<std::string> names{"cleared", "no_grasp", "failures", "attempts", "unstable"};
  return names;
}

struct ClutterRoundRecord {
  int index = 0;                ///< in the run's plan
  std::string detector;
  int seed_index = 0, round = 0;  ///< which seed, and the round within it
  std::uint64_t seed = 0;       ///< the scene's seed (the same for every detector)
  int placed = 0;               ///< objects in the workspace once the scene settled
  int cleared = 0;              ///< successful attempts
  int attempts = 0;             ///< grasps executed
  std::string ended;            ///< one of RoundEndNames()
  double round_s = 0.0;         ///< wall time (not part of the outcome)
};

std::string AttemptCsvHeader();
std::string AttemptCsvRow(const ClutterAttemptRecord& a);
/// @throws std::runtime_error naming `where` and the column for a malformed row.
ClutterAttemptRecord ParseAttemptCsvRow(const std::string& line, const std::string& where);

std::string RoundCsvHeader();
std::string RoundCsvRow(const ClutterRoundRecord& r);
ClutterRoundRecord ParseRoundCsvRow(const std::string& line, const std::string& where);

/// The complete rows of an attempts.csv / rounds.csv (a row cut off by a kill is dropped), added
/// by (round, step) / round index; a row already there is kept.
/// @throws std::runtime_error naming the file and line for a malformed row.
void ReadAttemptRows(const std::string& path, std::map<std::pair<int, int>, ClutterAttemptRecord>* rows);
void ReadRoundRows(const std::string& path, std::map<int, ClutterRoundRecord>* rows);

/// Header and rows, written atomically.
void WriteAttemptsCsv(const std::string& path, const std::vector<ClutterAttemptRecord>& rows);
void WriteRoundsCsv(const std::string& path, const std::vector<ClutterRoundRecord>& rows);

}  // namespace nasgrasp
