#pragma once
// The tables of a proxy study (model/proxy_study.h): how well each proxy ranks the architectures
// as the reference budget does. For every other budget, every zero-cost score, and the parameter
// and FLOP counts: Spearman's rho and Kendall's tau-b against the reference accuracy, each with a
// 95 % bootstrap interval over the architectures, the overlap of the top 20 %, and the cost per
// architecture. The reference's second seed against its first is the ceiling: no proxy can rank
// better than the reference agrees with itself.

#include <string>
#include <vector>

#include "model/proxy_study.h"

namespace nasgrasp {

struct ProxyRow {
  std::string proxy;        ///< a budget's name, grad_norm, log10_synflow, jacob_cov, params, flops, or the ceiling
  int n = 0;                ///< architectures scored by both
  double spearman = 0.0, spearman_low = 0.0, spearman_high = 0.0;
  double kendall = 0.0, kendall_low = 0.0, kendall_high = 0.0;
  double top_overlap = 0.0;  ///< of the top 20 % by the reference, the share also in the proxy's
  double seconds = 0.0;      ///< mean job time per architecture
  bool trained = false;      ///< a training budget (else a score of the untrained network)
};

struct ProxyValidation {
  std::vector<ProxyRow> rows;  ///< the ceiling first (when a second seed ran), then by Spearman
  std::string chosen;          ///< the cheapest proxy with Spearman >= 0.7 above params and FLOPs, else the best
  bool chosen_meets_target = false;
};

/// Needs the reference at replicate 0 for at least 3 architectures.
/// @throws std::invalid_argument otherwise.
ProxyValidation ValidateProxies(const std::vector<StudyRecord>& records, const std::string& reference);

/// proxy_validation.md and .csv, and proxy_vs_reference.png (each training budget's accuracy
/// against the reference's) in `dir`. Writes nothing while the reference has fewer than 3 records.
void WriteProxyValidation(const std::string& dir, const std::vector<StudyRecord>& records, const std::string& reference);

}  // namespace nasgrasp
