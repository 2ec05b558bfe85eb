// The one seed mixer (common/seeding.h): SplitMix64 gives the published reference outputs, and
// ItemSeed keeps the value every shipped experiment's trials were drawn with.

#include "common/seeding.h"

#include <gtest/gtest.h>

namespace nasgrasp {
namespace {

TEST(Seeding, SplitMix64GivesTheReferenceOutputs) {
  std::uint64_t state = 0;  // Vigna's splitmix64.c from state 0
  EXPECT_EQ(SplitMix64Next(&state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64Next(&state), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(SplitMix64Next(&state), 0x06C45D188009454FULL);
  state = 1234567;  // the example of the algorithm's published description
  EXPECT_EQ(SplitMix64Next(&state), 6457827717110365317ULL);
  EXPECT_EQ(SplitMix64Next(&state), 3203168211198807973ULL);
}

TEST(Seeding, ItemSeedKeepsItsValues) {
  // A change here redraws every pose, scene and trial: trials.csv of every run would change.
  EXPECT_EQ(ItemSeed(1, 2, 3), 12505311549618923850ULL);
  EXPECT_NE(ItemSeed(1, 2), ItemSeed(1, 3));
  EXPECT_NE(ItemSeed(1, 2), ItemSeed(2, 2));
}

}  // namespace
}  // namespace nasgrasp
