#pragma once
// Whether one score ranks a set of items as another does (a cheap proxy against a reference
// training, in the architecture search): Spearman's rho and Kendall's tau-b, both with ties
// handled, a percentile bootstrap interval over the items, and the overlap of the two top sets.

#include <cstdint>
#include <functional>
#include <vector>

namespace nasgrasp {

/// Ranks 1..n, ties sharing the mean of the ranks they span.
std::vector<double> AverageRanks(const std::vector<double>& values);

/// Spearman's rho: Pearson's correlation of the average ranks. 0 when either side is constant.
/// @throws std::invalid_argument for unequal sizes or fewer than 2 items.
double SpearmanRho(const std::vector<double>& a, const std::vector<double>& b);

/// Kendall's tau-b: (concordant - discordant) / sqrt((n0 - ties in a)(n0 - ties in b)) over the
/// n0 = n(n-1)/2 pairs. 0 when either side is constant. @throws as SpearmanRho.
double KendallTau(const std::vector<double>& a, const std::vector<double>& b);

/// The share of the top `fraction` of items by `a` (at least one item) that are also in the top
/// by `b`; higher is better on both. 1 = the same top set. @throws as SpearmanRho, and for a
/// fraction outside (0, 1].
double TopOverlap(const std::vector<double>& a, const std::vector<double>& b, double fraction);

struct BootstrapInterval {
  double estimate = 0.0;      ///< the statistic on all items
  double low = 0.0, high = 0.0;  ///< the 2.5 and 97.5 percentiles over the resamples
};

/// `statistic` on the items, and its 95 % percentile interval over `resamples` resamples of the
/// items with replacement, drawn from `seed` (resamples in which a side is constant count as 0).
BootstrapInterval Bootstrap(const std::vector<double>& a, const std::vector<double>& b,
                            const std::function<double(const std::vector<double>&, const std::vector<double>&)>& statistic,
                            int resamples = 2000, std::uint64_t seed = 0);

}  // namespace nasgrasp
