#include "common/calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace nasgrasp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mann-Whitney: each success-failure pair counts 1 when the success scores higher, 1/2 on a tie.
double Auroc(const std::vector<ScoredOutcome>& trials) {
  double wins = 0.0;
  long positives = 0, negatives = 0;
  for (const auto& a : trials) (a.success ? positives : negatives) += 1;
  if (positives == 0 || negatives == 0) return kNaN;
  for (const auto& a : trials) {
    if (!a.success) continue;
    for (const auto& b : trials) {
      if (b.success) continue;
      wins += a.score > b.score ? 1.0 : (a.score == b.score ? 0.5 : 0.0);
    }
  }
  return wins / (static_cast<double>(positives) * static_cast<double>(negatives));
}

std::vector<SelectivePoint> Selective(std::vector<ScoredOutcome> trials) {
  // Lowest score first; on equal scores failures first, so a tie never flatters the detector.
  std::stable_sort(trials.begin(), trials.end(), [](const ScoredOutcome& a, const ScoredOutcome& b) {
    return a.score != b.score ? a.score < b.score : (!a.success && b.success);
  });
  std::vector<SelectivePoint> out;
  const int n = static_cast<int>(trials.size());
  for (int tenth = 0; tenth < 10 && n > 0; ++tenth) {
    const int skip = n * tenth / 10;
    int successes = 0;
    for (int k = skip; k < n; ++k) successes += trials[k].success;
    out.push_back({static_cast<double>(skip) / n, static_cast<double>(successes) / (n - skip)});
  }
  return out;
}

}  // namespace

Calibration Calibrate(const std::vector<ScoredOutcome>& trials, int bins) {
  if (bins < 1) throw std::invalid_argument("calibration: at least one bin");
  Calibration c;
  c.trials = static_cast<int>(trials.size());
  std::vector<double> score_sum(bins, 0.0);
  for (int b = 0; b < bins; ++b) c.bins.push_back({static_cast<double>(b) / bins, static_cast<double>(b + 1) / bins});
  for (const auto& t : trials) {
    if (!std::isfinite(t.score)) throw std::invalid_argument("calibration: a score that is not a finite number");
    const double s = std::clamp(t.score, 0.0, 1.0);
    const int b = std::min(bins - 1, static_cast<int>(s * bins));
    ++c.bins[b].count;
    c.bins[b].successes += t.success;
    score_sum[b] += s;
  }
  c.ece = c.trials == 0 ? kNaN : 0.0;
  for (int b = 0; b < bins; ++b) {
    ReliabilityBin& bin = c.bins[b];
    if (bin.count == 0) continue;
    bin.mean_score = score_sum[b] / bin.count;
    c.ece += static_cast<double>(bin.count) / c.trials *
             std::abs(static_cast<double>(bin.successes) / bin.count - bin.mean_score);
  }
  c.auroc = Auroc(trials);
  c.selective = Selective(trials);
  return c;
}

}  // namespace nasgrasp
