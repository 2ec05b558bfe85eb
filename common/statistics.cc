#include "common/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace nasgrasp {
namespace {

double LogChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

// Continued fraction of the incomplete beta function (modified Lentz).
double BetaContinuedFraction(double x, double a, double b) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

}  // namespace

MeanStd ComputeMeanStd(const std::vector<double>& values) {
  MeanStd r;
  r.n = static_cast<int>(values.size());
  if (r.n == 0) return r;
  for (double v : values) r.mean += v;
  r.mean /= r.n;
  if (r.n > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - r.mean) * (v - r.mean);
    r.std = std::sqrt(ss / (r.n - 1));
  }
  return r;
}

double RegularizedIncompleteBeta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                           b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_front) * BetaContinuedFraction(x, a, b) / a;
  return 1.0 - std::exp(log_front) * BetaContinuedFraction(1.0 - x, b, a) / b;
}

double StudentTCdf(double t, int dof) {
  const double v = dof;
  const double tail = 0.5 * RegularizedIncompleteBeta(v / (v + t * t), v / 2.0, 0.5);
  return t >= 0 ? 1.0 - tail : tail;
}

TTestResult PairedTTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired t-test: the two samples differ in size");
  if (a.size() < 2) throw std::invalid_argument("paired t-test needs at least 2 pairs");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const MeanStd m = ComputeMeanStd(d);
  TTestResult r;
  r.dof = m.n - 1;
  if (m.std == 0.0) {
    r.t = m.mean == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), m.mean);
    r.p_two_sided = m.mean == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = m.mean / (m.std / std::sqrt(static_cast<double>(m.n)));
  r.p_two_sided = 2.0 * (1.0 - StudentTCdf(std::abs(r.t), r.dof));
  return r;
}

Wilson WilsonInterval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double FisherLowerTail(int k1, int n1, int k2, int n2) {
  // Hypergeometric: of K = k1 + k2 successes among N = n1 + n2 trials, how many fall in sample 1.
  const int K = k1 + k2, N = n1 + n2;
  const double log_total = LogChoose(N, K);
  double p = 0.0;
  for (int x = std::max(0, K - n2); x <= std::min(k1, K); ++x) {
    p += std::exp(LogChoose(n1, x) + LogChoose(n2, K - x) - log_total);
  }
  return std::min(1.0, p);
}

double FisherUpperTail(int k1, int n1, int k2, int n2) {
  // k1 or more successes in sample 1 is (n1 - k1) or fewer failures there.
  return FisherLowerTail(n1 - k1, n1, n2 - k2, n2);
}

std::vector<double> HolmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  for (std::size_t i = 0; i < m; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;  // adjusted p-values never fall along the sorted order
  for (std::size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, (m - j) * p[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

double DetectableDrop(int n1, int k2, int n2, double alpha, double power) {
  // The test flags k1 <= k_max (its p-value grows with k1); P(k1 <= k_max) falls as p1 grows.
  int k_max = -1;
  while (k_max + 1 <= n1 && FisherLowerTail(k_max + 1, n1, k2, n2) < alpha) ++k_max;
  if (k_max < 0) return -1.0;
  auto flagged = [&](double p1) {
    double sum = 0.0;
    for (int k = 0; k <= k_max; ++k) {
      sum += std::exp(LogChoose(n1, k) + k * std::log(p1) + (n1 - k) * std::log1p(-p1));
    }
    return sum;
  };
  const double baseline = static_cast<double>(k2) / n2;
  double low = 1e-12, high = baseline;  // flagged(low) ~ 1 >= power
  if (flagged(high) >= power) return 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (flagged(mid) >= power ? low : high) = mid;
  }
  return baseline - low;
}

}  // namespace nasgrasp
