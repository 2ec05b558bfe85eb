// Known-answer physics in the trials' own simulation: the friction law of a parallel grip (held
// iff m g < 2 mu F) for the three primitives at 20 N per pad, found by bisection on the mass, and
// light objects squeezed hard; the contact height of every catalogue rigid object and mesh twin;
// rest and rolling; and the physics-check table's layout. The other forces, the mesh twins'
// friction law, torsion and squeeze run in PhysicsCheck.all_rows (`nasgrasp physics-check
// --json`, tests/runner/physics_check/CMakeLists.txt), in the default suite too.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "runner/physics_check/physics_checks.h"

#include <cmath>

namespace nasgrasp {
namespace {

TEST(PhysicsChecksTest, FrictionLawHoldsForTheThreePrimitivesAt20N) {
  PhysicsCheckConfig config;
  config.shapes = {"box", "cylinder", "sphere"};
  config.forces_n = {20.0};
  const auto rows = FrictionLawRows(config);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    SCOPED_TRACE(row.scenario);
    EXPECT_NEAR(row.analytic, 2 * 0.8 * 20.0 / 9.81, 1e-9);  // mu = pad 1.0 x object 0.8
    EXPECT_TRUE(row.pass) << row.simulated << " kg " << row.note;
    EXPECT_NEAR(row.simulated, row.analytic, 0.15 * row.analytic);
  }
}

// The law's other side: 5-10 g primitives squeezed at 40-80 N per pad (F / m up to 8,000 m/s^2)
// stay held through the experiments' 20 cm lift and 1 s hold. With the solver capped at 150
// iterations the 10 g box at 80 N was squeezed out of every grip (docs/physics.md, setting 13).
TEST(PhysicsChecksTest, LightObjectsSqueezedHardStayHeld) {
  const auto rows = LightObjectRows(PhysicsCheckConfig{});
  ASSERT_EQ(rows.size(), 9u);  // box, cylinder, sphere x 3 (mass, force) pairs
  for (const auto& row : rows) {
    SCOPED_TRACE(row.scenario);
    EXPECT_EQ(row.simulated, 3.0) << row.note;
    EXPECT_TRUE(row.pass);
  }
}

TEST(PhysicsChecksTest, EveryRigidObjectRestsOnTheTable) {
  const auto rows = ContactHeightRows();
  EXPECT_GE(rows.size(), 20u);  // 3 primitives, their 3 mesh twins and the catalogue's rigid objects
  for (const auto& row : rows) {
    SCOPED_TRACE(row.scenario);
    EXPECT_TRUE(row.pass) << row.simulated << " mm " << row.note;
    EXPECT_LE(std::abs(row.simulated), 0.3);
  }
}

TEST(PhysicsChecksTest, RoundObjectsComeToRestAndRollAsFarAsTheirRollingResistanceSays) {
  PhysicsCheckConfig config;
  const auto rows = RestAndRollingRows(config);
  ASSERT_EQ(rows.size(), 6u);  // sphere, sphere mesh, cylinder on its side: at rest, rolling
  for (const auto& row : rows) {
    SCOPED_TRACE(row.scenario);
    EXPECT_TRUE(row.pass) << row.simulated << " " << row.note;
  }
  // The rolling distance is the law's, not merely finite: 0.2 m/s, b = 0.4 mm, r = 3 cm, sphere.
  EXPECT_NEAR(rows[1].analytic, 0.04 * 1.4 * 0.03 / (2 * 0.0004 * 9.81), 1e-6);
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
