// DetectableDrop against an independent exact computation and against simulated runs; the
// Fisher tails and Holm's adjustment against hand counts.

#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "common/statistics.h"

namespace nasgrasp {
namespace {

// Exact figures from Python's math.comb (integer arithmetic, the table in docs/experiments.md).
TEST(DetectableDropTest, AgreesWithAnExactComputation) {
  EXPECT_NEAR(100 * DetectableDrop(30, 94, 100), 19.07, 0.01);
  EXPECT_NEAR(100 * DetectableDrop(100, 94, 100), 10.67, 0.01);
  EXPECT_NEAR(100 * DetectableDrop(400, 94, 100), 7.57, 0.01);
  EXPECT_NEAR(100 * DetectableDrop(50, 47, 50), 18.14, 0.01);
  EXPECT_NEAR(100 * DetectableDrop(100, 100, 100), 6.63, 0.01);
  // One trial against 1 of 2 can never reach p < 0.05.
  EXPECT_LT(DetectableDrop(1, 1, 2), 0.0);
}

// Runs drawn at the detectable rate are flagged about 80 % of the time, and 3 points above it
// clearly less often.
TEST(DetectableDropTest, SimulatedRunsAreFlaggedWithThePower) {
  const int n1 = 100, k2 = 94, n2 = 100;
  const double p1 = 0.94 - DetectableDrop(n1, k2, n2);
  auto flagged = [&](double p, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::binomial_distribution<int> run(n1, p);
    int hits = 0;
    const int draws = 20000;
    for (int i = 0; i < draws; ++i) hits += FisherLowerTail(run(rng), n1, k2, n2) < 0.05;
    return static_cast<double>(hits) / draws;
  };
  EXPECT_NEAR(flagged(p1, 1), 0.80, 0.01);  // binomial standard error of 20,000 draws: 0.003
  EXPECT_LT(flagged(p1 + 0.03, 2), 0.65);
}

// The Wilson interval's closed forms: with k = 0 the upper bound is z^2 / (n + z^2); with
// k = n the lower bound is n / (n + z^2); at k = n / 2 it is symmetric about 1/2 with half-width
// z sqrt(1/(4n) + z^2/(4n^2)) / (1 + z^2/n).
TEST(WilsonTest, ClosedFormsAtTheEndsAndTheMiddle) {
  const double z = 1.96, z2 = z * z;
  EXPECT_DOUBLE_EQ(WilsonInterval(0, 10).low, 0.0);
  EXPECT_NEAR(WilsonInterval(0, 10).high, z2 / (10 + z2), 1e-12);  // 0.27753
  EXPECT_NEAR(WilsonInterval(10, 10).low, 10 / (10 + z2), 1e-12);  // 0.72246
  EXPECT_DOUBLE_EQ(WilsonInterval(10, 10).high, 1.0);
  const double half = z * std::sqrt(1.0 / 40 + z2 / 400) / (1 + z2 / 10);  // 0.26341
  EXPECT_NEAR(WilsonInterval(5, 10).low, 0.5 - half, 1e-12);
  EXPECT_NEAR(WilsonInterval(5, 10).high, 0.5 + half, 1e-12);
  EXPECT_DOUBLE_EQ(WilsonInterval(0, 0).low, 0.0);  // no trials: nothing known
  EXPECT_DOUBLE_EQ(WilsonInterval(0, 0).high, 1.0);
}

// Three of six items drawn: with all 3 successes drawn, 1 way in C(6,3) = 20; with 2 of the 3,
// 9 + 1 ways of 20 reach 2 or more.
TEST(FisherTest, UpperTailCountsTheDrawsAsExtremeOrMore) {
  EXPECT_NEAR(FisherUpperTail(3, 3, 0, 3), 1.0 / 20, 1e-12);
  EXPECT_NEAR(FisherUpperTail(2, 3, 1, 3), 10.0 / 20, 1e-12);
  EXPECT_NEAR(FisherUpperTail(0, 3, 3, 3), 1.0, 1e-12);
  // The two tails of one table overlap by exactly the table's own probability, 9/20.
  EXPECT_NEAR(FisherUpperTail(2, 3, 1, 3) + FisherLowerTail(2, 3, 1, 3), 1.0 + 9.0 / 20, 1e-12);
}

// By hand, m = 4: sorted 0.01, 0.03, 0.04, 0.5 are multiplied by 4, 3, 2, 1 (0.04, 0.09, 0.08,
// 0.5) and made non-decreasing (0.08 -> 0.09); returned in the input's order.
TEST(HolmTest, StepsDownAndKeepsTheOrder) {
  const auto adjusted = HolmAdjust({0.01, 0.04, 0.03, 0.5});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.04, 1e-12);
  EXPECT_NEAR(adjusted[1], 0.09, 1e-12);
  EXPECT_NEAR(adjusted[2], 0.09, 1e-12);
  EXPECT_NEAR(adjusted[3], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(HolmAdjust({0.6, 0.7})[1], 1.0);  // capped at 1
  EXPECT_TRUE(HolmAdjust({}).empty());
}

}  // namespace
}  // namespace nasgrasp
