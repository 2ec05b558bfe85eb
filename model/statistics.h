#pragma once
// Small statistics for comparing runs: mean and sample standard deviation, the paired t-test,
// and the Student t distribution it needs.

#include <vector>

namespace nasgrasp {

struct MeanStd {
  double mean = 0.0, std = 0.0;  ///< std: sample standard deviation (n - 1); 0 for n < 2
  int n = 0;
};
MeanStd ComputeMeanStd(const std::vector<double>& values);

struct TTestResult {
  double t = 0.0;
  int dof = 0;
  double p_two_sided = 1.0;
};
/// Paired t-test of a - b. @throws std::invalid_argument for unequal sizes or fewer than 2 pairs.
TTestResult PairedTTest(const std::vector<double>& a, const std::vector<double>& b);

/// P(T <= t) for Student's t with `dof` degrees of freedom.
double StudentTCdf(double t, int dof);

/// The regularised incomplete beta function I_x(a, b).
double RegularizedIncompleteBeta(double x, double a, double b);

}  // namespace nasgrasp
