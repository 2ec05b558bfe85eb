#include "common/rank_correlation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace nasgrasp {
namespace {

void CheckPair(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("rank correlation of " + std::to_string(a.size()) + " against " +
                                std::to_string(b.size()) + " values: the sizes must match");
  }
  if (a.size() < 2) throw std::invalid_argument("rank correlation needs at least 2 items");
}

double Pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = x.size();
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

// Indices of the top max(1, round(fraction * n)) items by value, highest first (ties by index).
std::vector<std::size_t> TopSet(const std::vector<double>& v, double fraction) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return v[i] > v[j]; });
  const std::size_t k = std::max<std::size_t>(1, std::lround(fraction * v.size()));
  order.resize(std::min(k, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace

std::vector<double> AverageRanks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  std::vector<double> ranks(values.size());
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start + 1;
    while (end < order.size() && values[order[end]] == values[order[start]]) ++end;
    const double mean_rank = (start + 1 + end) / 2.0;  // ranks start+1 .. end
    for (std::size_t k = start; k < end; ++k) ranks[order[k]] = mean_rank;
    start = end;
  }
  return ranks;
}

double SpearmanRho(const std::vector<double>& a, const std::vector<double>& b) {
  CheckPair(a, b);
  return Pearson(AverageRanks(a), AverageRanks(b));
}

double KendallTau(const std::vector<double>& a, const std::vector<double>& b) {
  CheckPair(a, b);
  double concordant = 0, discordant = 0, ties_a = 0, ties_b = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const double da = a[i] - a[j], db = b[i] - b[j];
      if (da == 0) ties_a += 1;
      if (db == 0) ties_b += 1;
      if (da * db > 0) concordant += 1;
      if (da * db < 0) discordant += 1;
    }
  }
  const double pairs = a.size() * (a.size() - 1) / 2.0;
  const double denominator = std::sqrt((pairs - ties_a) * (pairs - ties_b));
  return denominator > 0 ? (concordant - discordant) / denominator : 0.0;
}

double TopOverlap(const std::vector<double>& a, const std::vector<double>& b, double fraction) {
  CheckPair(a, b);
  if (!(fraction > 0 && fraction <= 1)) {
    throw std::invalid_argument("top fraction must be in (0, 1], got " + std::to_string(fraction));
  }
  const auto top_a = TopSet(a, fraction), top_b = TopSet(b, fraction);
  std::vector<std::size_t> common;
  std::set_intersection(top_a.begin(), top_a.end(), top_b.begin(), top_b.end(), std::back_inserter(common));
  return static_cast<double>(common.size()) / top_a.size();
}

BootstrapInterval Bootstrap(const std::vector<double>& a, const std::vector<double>& b,
                            const std::function<double(const std::vector<double>&, const std::vector<double>&)>& statistic,
                            int resamples, std::uint64_t seed) {
  CheckPair(a, b);
  if (resamples < 1) throw std::invalid_argument("bootstrap needs at least 1 resample, got " + std::to_string(resamples));
  BootstrapInterval out;
  out.estimate = statistic(a, b);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, a.size() - 1);
  std::vector<double> values;
  std::vector<double> ra(a.size()), rb(b.size());
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::size_t i = pick(rng);
      ra[k] = a[i];
      rb[k] = b[i];
    }
    values.push_back(statistic(ra, rb));
  }
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) { return values[std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()))]; };
  out.low = at(0.025);
  out.high = at(0.975);
  return out;
}

}  // namespace nasgrasp
