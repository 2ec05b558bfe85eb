// Known-answer physics: the friction law of a parallel grip (held iff m g < 2 mu F) for the box
// and the sphere at 20 N per pad, found by bisection on the mass in the trials' own simulation;
// and the physics-check table's layout. The cylinder's row and the contact heights of meshes do
// not pass yet (issue #10); `nasgrasp physics-check` reports them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "runner/physics_checks.h"

namespace nasgrasp {
namespace {

TEST(PhysicsChecksTest, FrictionLawHoldsForTheBoxAndTheSphereAt20N) {
  PhysicsCheckConfig config;
  config.shapes = {"box", "sphere"};
  config.forces_n = {20.0};
  const auto rows = FrictionLawRows(config);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    SCOPED_TRACE(row.scenario);
    EXPECT_NEAR(row.analytic, 2 * 0.8 * 20.0 / 9.81, 1e-9);  // mu = pad 1.0 x object 0.8
    EXPECT_TRUE(row.pass) << row.simulated << " kg " << row.note;
    EXPECT_NEAR(row.simulated, row.analytic, 0.15 * row.analytic);
  }
}

TEST(PhysicsChecksTest, TableShowsEveryColumnAndFlagsFailures) {
  PhysicsCheckRow good;
  good.scenario = "a";
  good.quantity = "q";
  good.analytic = 1.0;
  good.simulated = 1.05;
  good.error = 0.05;
  good.tolerance = 0.15;
  good.pass = true;
  PhysicsCheckRow bad = good;
  bad.scenario = "b";
  bad.pass = false;
  bad.note = "why";
  const std::string table = FormatPhysicsTable({good, bad});
  EXPECT_THAT(table, ::testing::HasSubstr("analytic"));
  EXPECT_THAT(table, ::testing::HasSubstr("5.0% (15%)  yes"));
  EXPECT_THAT(table, ::testing::HasSubstr("NO  why"));
}

}  // namespace
}  // namespace nasgrasp
