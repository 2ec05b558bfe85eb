#include "model/zero_cost.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

ArchSpec Small(const char* arch, int channels = 16) {
  ArchSpec spec;
  spec.arch = arch;
  spec.channels = channels;
  spec.input_size = 64;
  return spec;
}

TEST(ZeroCostTest, EveryNetworkGetsFiniteRepeatableScores) {
  torch::manual_seed(1);
  const torch::Tensor x = torch::rand({4, 4, 64, 64}), y = torch::rand({4, 4, 64, 64});
  for (const char* arch : {kModelTwo, "ggcnn", "grconvnet"}) {
    const ZeroCostScores a = ScoreZeroCost(Small(arch), x, y, 0);
    EXPECT_TRUE(std::isfinite(a.grad_norm) && a.grad_norm > 0) << arch;
    EXPECT_TRUE(std::isfinite(a.log10_synflow)) << arch;
    EXPECT_TRUE(std::isfinite(a.jacob_cov)) << arch;
    EXPECT_GT(a.params, 0) << arch;
    EXPECT_GT(a.flops, 0) << arch;
    const ZeroCostScores b = ScoreZeroCost(Small(arch), x, y, 0);
    EXPECT_EQ(a.grad_norm, b.grad_norm) << arch;
    EXPECT_EQ(a.log10_synflow, b.log10_synflow) << arch;
    EXPECT_EQ(a.jacob_cov, b.jacob_cov) << arch;
    EXPECT_NE(ScoreZeroCost(Small(arch), x, y, 1).grad_norm, a.grad_norm) << arch;
  }
}

// Synflow is data-free (an all-ones input), and it grows with the paths through the network:
// twice the channels, more of them.
TEST(ZeroCostTest, SynflowIgnoresTheImagesAndGrowsWithWidth) {
  torch::manual_seed(2);
  const torch::Tensor x = torch::rand({2, 4, 64, 64}), y = torch::rand({2, 4, 64, 64});
  const double narrow = ScoreZeroCost(Small(kModelTwo, 16), x, y, 0).log10_synflow;
  EXPECT_DOUBLE_EQ(ScoreZeroCost(Small(kModelTwo, 16), torch::rand({2, 4, 64, 64}), y, 0).log10_synflow, narrow);
  EXPECT_GT(ScoreZeroCost(Small(kModelTwo, 32), x, y, 0).log10_synflow, narrow + 1.0);
}

// A batch of one image repeated gives input gradients that are all alike: a correlation matrix of
// ones, eigenvalues B and B - 1 zeros, so jacob_cov = -(log(B + k) + 1 / (B + k)) - (B - 1)(log k + 1 / k).
TEST(ZeroCostTest, JacobCovOfIdenticalImagesHasItsClosedForm) {
  torch::manual_seed(3);
  const int b = 4;
  const torch::Tensor x = torch::rand({1, 4, 64, 64}).repeat({b, 1, 1, 1}), y = torch::rand({b, 4, 64, 64});
  const double k = 1e-5;
  const double expected = -(std::log(b + k) + 1 / (b + k)) - (b - 1) * (std::log(k) + 1 / k);
  EXPECT_NEAR(ScoreZeroCost(Small("ggcnn"), x, y, 0).jacob_cov, expected, 1e-3 * std::abs(expected));
  // Different images are told apart: a far higher score.
  EXPECT_GT(ScoreZeroCost(Small("ggcnn"), torch::rand({b, 4, 64, 64}), y, 0).jacob_cov, expected / 10);
}

TEST(ZeroCostTest, ABatchOfOneOrTheWrongChannelsIsRefused) {
  EXPECT_THAT(ErrorOf([] { ScoreZeroCost(Small("ggcnn"), torch::rand({1, 4, 64, 64}), torch::rand({1, 4, 64, 64}), 0); }),
              HasSubstr("at least 2 images with 4 channels, got 1 images of 4 channels"));
  EXPECT_THAT(ErrorOf([] { ScoreZeroCost(Small("ggcnn"), torch::rand({2, 1, 64, 64}), torch::rand({2, 4, 64, 64}), 0); }),
              HasSubstr("got 2 images of 1 channels"));
}

}  // namespace
}  // namespace nasgrasp
