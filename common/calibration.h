#pragma once
// Whether a detector's score predicts its success: the reliability diagram's bins, the expected
// calibration error, the AUROC of the score for success, and the success rate when the
// lowest-scored trials are skipped. A user stops, retries or hands over on that score.

#include <vector>

namespace nasgrasp {

struct ScoredOutcome {
  double score = 0.0;  ///< the detector's score for the executed grasp
  bool success = false;
};

struct ReliabilityBin {
  double low = 0.0, high = 0.0;  ///< score range, [low, high) (the last bin includes 1)
  int count = 0, successes = 0;
  double mean_score = 0.0;  ///< of the trials in the bin (0 when empty)
};

struct SelectivePoint {
  double skipped = 0.0;  ///< share of the trials skipped, the lowest scores first
  double success_rate = 0.0;  ///< of the trials kept
};

struct Calibration {
  int trials = 0;  ///< scored trials
  std::vector<ReliabilityBin> bins;
  /// Sum over bins of (count / trials) * |success rate - mean score|; scores are clipped to
  /// [0, 1] for it, so a score on another scale shows as miscalibrated. NaN without trials.
  double ece = 0.0;
  /// P(a random success scores above a random failure), ties counting one half (Mann-Whitney);
  /// NaN when the trials hold only successes or only failures.
  double auroc = 0.0;
  std::vector<SelectivePoint> selective;  ///< skipping 0 %, 10 %, ..., 90 % of the trials
};

/// @throws std::invalid_argument for fewer than one bin or a score that is not finite.
Calibration Calibrate(const std::vector<ScoredOutcome>& trials, int bins = 10);

}  // namespace nasgrasp
