#pragma once
// Small statistics for comparing runs: mean and sample standard deviation, the paired t-test and
// the Student t distribution it needs, and for success counts the Wilson interval and the
// one-sided Fisher exact test (either tail), and Holm's correction for many tests.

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

struct Wilson {
  double low = 0.0, high = 0.0;
};
/// The Wilson score interval of k successes in n trials at z (1.96 = 95 %).
Wilson WilsonInterval(int k, int n, double z = 1.96);

/// One-sided Fisher exact test: the probability of seeing k1 or fewer successes in n1 trials when
/// both samples (k1 of n1, k2 of n2) share one success rate. Small = sample 1 is worse.
double FisherLowerTail(int k1, int n1, int k2, int n2);

/// The other tail: the probability of k1 or more successes in n1 trials under the same null.
/// Small = sample 1 is better.
double FisherUpperTail(int k1, int n1, int k2, int n2);

/// Holm's step-down adjustment of p-values for a family of tests, in the input's order: the
/// family-wise error stays at alpha when every adjusted p below alpha is called significant.
std::vector<double> HolmAdjust(const std::vector<double>& p);

/// The smallest drop in success rate that FisherLowerTail, at `alpha`, detects with probability
/// `power` in a run of n1 trials, against a baseline of k2 successes in n2 trials: the run's true
/// rate p1 is lowered from k2 / n2 until P(the run's k1 gives a p-value below alpha) >= power.
/// @returns k2 / n2 - p1 (a rate, 0..1), or a negative value when no run of n1 trials can be
///   flagged (too few trials, or a baseline too low).
double DetectableDrop(int n1, int k2, int n2, double alpha = 0.05, double power = 0.8);

}  // namespace nasgrasp
