#include "common/rank_correlation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

TEST(RankCorrelationTest, TiesShareTheMeanOfTheirRanks) {
  EXPECT_THAT(AverageRanks({10, 20, 20, 5, 20}), ElementsAre(2, 4, 4, 1, 4));
}

// Hand counts on five items with the last two swapped: sum of squared rank differences 2, so
// rho = 1 - 6 * 2 / (5 * 24) = 0.9; one discordant pair of ten, so tau = (9 - 1) / 10 = 0.8.
TEST(RankCorrelationTest, OneSwapGivesTheHandCountedRhoAndTau) {
  const std::vector<double> a{1, 2, 3, 4, 5}, b{1, 2, 3, 5, 4};
  EXPECT_NEAR(SpearmanRho(a, b), 0.9, 1e-12);
  EXPECT_NEAR(KendallTau(a, b), 0.8, 1e-12);
  const std::vector<double> reversed{5, 4, 3, 2, 1};
  EXPECT_NEAR(SpearmanRho(a, reversed), -1.0, 1e-12);
  EXPECT_NEAR(KendallTau(a, reversed), -1.0, 1e-12);
  // Monotone, not linear: ranks only.
  EXPECT_NEAR(SpearmanRho(a, {1, 8, 27, 64, 125}), 1.0, 1e-12);
}

// Tau-b with a tie in one side: 5 concordant pairs, the tied pair in neither count,
// 5 / sqrt((6 - 1) * (6 - 0)).
TEST(RankCorrelationTest, KendallTauBCorrectsForTies) {
  EXPECT_NEAR(KendallTau({1, 2, 2, 3}, {1, 2, 3, 4}), 5 / std::sqrt(30.0), 1e-12);
  EXPECT_EQ(KendallTau({1, 1, 1}, {1, 2, 3}), 0.0);
  EXPECT_EQ(SpearmanRho({1, 1, 1}, {1, 2, 3}), 0.0);
}

TEST(RankCorrelationTest, TopOverlapCountsTheSharedTopItems) {
  // Top 2 of a: items 0, 1; of b: items 0, 2.
  EXPECT_DOUBLE_EQ(TopOverlap({5, 4, 3, 2, 1}, {5, 1, 4, 2, 3}, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(TopOverlap({5, 4, 3, 2, 1}, {5, 4, 3, 2, 1}, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(TopOverlap({5, 4, 3, 2, 1}, {1, 2, 3, 4, 5}, 0.2), 0.0);
  EXPECT_THAT(ErrorOf([] { TopOverlap({1, 2}, {1, 2}, 0.0); }), HasSubstr("top fraction"));
}

// On 40 independent pairs the interval holds 0 and the estimate; on a strong relation it stays
// well above 0. The same seed gives the same interval.
TEST(RankCorrelationTest, BootstrapIntervalsBracketTheEstimate) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x, independent, related;
  for (int i = 0; i < 40; ++i) {
    x.push_back(noise(rng));
    independent.push_back(noise(rng));
    related.push_back(x.back() + 0.3 * noise(rng));
  }
  const BootstrapInterval none = Bootstrap(x, independent, SpearmanRho, 1000, 1);
  EXPECT_DOUBLE_EQ(none.estimate, SpearmanRho(x, independent));
  EXPECT_LT(none.low, 0.0);
  EXPECT_GT(none.high, 0.0);
  EXPECT_LE(none.low, none.estimate);
  EXPECT_GE(none.high, none.estimate);
  const BootstrapInterval strong = Bootstrap(x, related, KendallTau, 1000, 1);
  EXPECT_GT(strong.low, 0.5);
  EXPECT_LE(strong.high, 1.0);
  const BootstrapInterval again = Bootstrap(x, related, KendallTau, 1000, 1);
  EXPECT_EQ(again.low, strong.low);
  EXPECT_EQ(again.high, strong.high);
}

TEST(RankCorrelationTest, MismatchedOrTooFewItemsAreRefused) {
  EXPECT_THAT(ErrorOf([] { SpearmanRho({1, 2, 3}, {1, 2}); }), HasSubstr("3 against 2"));
  EXPECT_THAT(ErrorOf([] { KendallTau({1}, {1}); }), HasSubstr("at least 2"));
  EXPECT_THAT(ErrorOf([] { Bootstrap({1, 2}, {1, 2}, SpearmanRho, 0); }), HasSubstr("at least 1 resample"));
}

}  // namespace
}  // namespace nasgrasp
