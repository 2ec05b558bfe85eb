#include "objects/catalogue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <filesystem>
#include <fstream>
#include <set>

#include "sim/trial/settle_check.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("nasgrasp_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

using nasgrasp::testing::ErrorOf;

TEST(CatalogueTest, ShippedCatalogueHasThePapersObjectSets) {
  const Catalogue& catalogue = Catalogue::Default();
  int targets = 0, distractors = 0, deformables = 0, unseen = 0;
  for (const auto& e : catalogue.entries()) {
    targets += e.category == "target";
    distractors += e.category == "distractor";
    deformables += e.category == "deformable";
    unseen += e.category == "unseen";
    if (e.soft) continue;  // made from the soft model, no mesh file
    EXPECT_TRUE(std::filesystem::exists(e.mesh_path)) << e.mesh_path;
  }
  EXPECT_EQ(targets, 10);
  EXPECT_EQ(distractors, 3);
  EXPECT_EQ(deformables, 5);
  for (const char* name : {"sponge", "bubble_wrap", "tissue", "plastic_box", "paper_core"}) {
    ASSERT_NE(catalogue.Find(name), nullptr) << name;
    EXPECT_TRUE(catalogue.Find(name)->soft.has_value()) << name;
  }
  EXPECT_GE(unseen, 2);
  ASSERT_NE(catalogue.Find("glass"), nullptr);
  EXPECT_TRUE(catalogue.Find("glass")->transparent);
  ASSERT_NE(catalogue.Find("cable"), nullptr);  // the flexible unseen object
  EXPECT_TRUE(catalogue.Find("cable")->soft.has_value());
}

TEST(CatalogueTest, EveryObjectSettlesWithoutSinkingOrExploding) {
  for (const auto& e : Catalogue::Default().entries()) {
    const SettleReport report = CheckSettling(Catalogue::Default().Spec(e), 0.02, 2.0);
    EXPECT_TRUE(report.settled) << e.name << ": " << report.problem;
    EXPECT_LT(report.sink_m, 0.002) << e.name;
    EXPECT_GE(report.settle_time_s, 0.0) << e.name;
  }
}

TEST(CatalogueTest, HandPickedGraspOfEachRigidTarget) {
  // Each target at three yaws, every one held: the bottle's neck and the ball, which slipped as
  // faceted hulls, collide as exact cylinders and spheres (docs/objects.md).
  for (const auto& e : Catalogue::Default().entries()) {
    if (e.category != "target") continue;
    const ObjectSpec spec = Catalogue::Default().Spec(e);
    for (double yaw : {0.0, 1.2, 2.5}) {
      ObjectPlacement placement;
      placement.yaw = yaw;
      const TrialResult trial = RunTrial(TrialConfig{}, spec, placement, std::nullopt);
      EXPECT_TRUE(trial.grasp.success)
          << e.name << " at yaw " << yaw << ": " << ReasonName(trial.grasp.reason) << ", "
          << trial.grasp.detail;
    }
  }
}

TEST(CatalogueTest, MalformedYamlNamesFileAndLine) {
  const auto dir = TempDir("catalogue_malformed");
  const std::string path = Write(dir / "c.yaml", "objects:\n  - {name: a, category: [\n");
  const std::string message = ErrorOf([&] { Catalogue::Load(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("malformed YAML at line"));
}

TEST(CatalogueTest, BadEntriesAreAllReportedWithValidValues) {
  const auto dir = TempDir("catalogue_bad");
  const std::string path = Write(dir / "c.yaml", R"(objects:
  - {name: a, category: food, mesh: a.obj, mass_kg: 0.1, grasp: {z: 0.01}}
  - {name: b, category: target, mesh: b.obj, mass_kg: -1, colour: [1, 0, 0], grasp: {z: 0.01}}
)");
  const std::string message = ErrorOf([&] { Catalogue::Load(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("objects[0] (a).category: must be one of target, distractor"));
  EXPECT_THAT(message, HasSubstr("objects[1] (b).colour: unknown field (valid: name, category, mesh"));
  EXPECT_THAT(message, HasSubstr("objects[1] (b).mass_kg: must be > 0 (got -1)"));
}

TEST(CatalogueTest, BadSoftBlocksNameTheField) {
  const auto dir = TempDir("catalogue_bad_soft");
  const std::string path = Write(dir / "c.yaml", R"(objects:
  - {name: s, category: deformable, mass_kg: 0.01, grasp: {z: 0.01}, soft: {model: jelly, stiffness: 3, damage: {}}}
  - {name: t, category: deformable, mass_kg: 0.01, mesh: t.obj, grasp: {z: 0.01}, soft: {model: volume, damage: {max_strain: 0.5}}}
)");
  const std::string message = ErrorOf([&] { Catalogue::Load(path); });
  EXPECT_THAT(message, HasSubstr("objects[0] (s).soft.model: must be one of volume, cloth, shell (got 'jelly')"));
  EXPECT_THAT(message, HasSubstr("objects[0] (s).soft.stiffness: unknown field"));
  EXPECT_THAT(message, HasSubstr("objects[0] (s).soft.damage: needs at least one of"));
  EXPECT_THAT(message, HasSubstr("objects[1] (t).mesh: give either `mesh` or `soft`"));
}

TEST(UserMeshTest, EmptyMalformedDegenerateAndTooLargeAreRejected) {
  const auto dir = TempDir("user_meshes");
  const std::string empty = Write(dir / "empty.obj", "");
  EXPECT_THAT(ErrorOf([&] { ResolveObject(empty, 1.0, 0.1); }), HasSubstr(empty));
  const std::string malformed = Write(dir / "broken.stl", "solid x\n facet normal 0 0 1\n garbage\n");
  EXPECT_THAT(ErrorOf([&] { ResolveObject(malformed, 1.0, 0.1); }), HasSubstr(malformed));
  const std::string flat =
      Write(dir / "flat.obj", "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0.05 0.05 0\nf 1 2 3\nf 2 4 3\n");
  EXPECT_THAT(ErrorOf([&] { ResolveObject(flat, 1.0, 0.1); }), HasSubstr("degenerate (zero volume"));
  // A 20 cm cube: no part fits between fingers that open 85 mm.
  std::string cube;
  for (int i = 0; i < 8; ++i) {
    cube += "v " + std::to_string(i & 1 ? 0.2 : 0) + " " + std::to_string(i & 2 ? 0.2 : 0) + " " +
            std::to_string(i & 4 ? 0.2 : 0) + "\n";
  }
  cube += "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\n"
          "f 2 4 6\nf 4 8 6\n";
  const std::string big = Write(dir / "big.obj", cube);
  EXPECT_THAT(ErrorOf([&] { ResolveObject(big, 1.0, 0.5); }), HasSubstr("too large for the gripper"));
  // The same cube scaled to 4 cm is fine, and graspable.
  const ObjectSpec small = ResolveObject(big, 0.2, 0.05);
  ASSERT_TRUE(small.rigid.has_value());
  EXPECT_NEAR(NarrowestHorizontalWidth(*small.rigid), 0.04, 1e-4);
  GraspCommand command;
  command.p_WT = Eigen::Vector3d(0.5, 0.0, 0.025);
  ObjectPlacement placement;
  placement.x = 0.48;  // the mesh's origin is a corner: its centre lands at (0.5, 0.02)
  placement.y = -0.02;
  const TrialResult trial = RunTrial(TrialConfig{}, small, placement, command);
  EXPECT_TRUE(trial.grasp.success) << trial.grasp.detail;
}

TEST(UserMeshTest, UnknownNameListsEveryValidOne) {
  const std::string message = ErrorOf([] { ResolveObject("teapot", 0, 0); });
  EXPECT_THAT(message, HasSubstr("box, cylinder, sphere, carton, can"));
  EXPECT_THAT(message, HasSubstr(".obj/.stl/.ply"));
}

TEST(CatalogueTest, WrittenCatalogueReadsBackToTheSameEntries) {
  const Catalogue& shipped = Catalogue::Default();
  const auto dir = TempDir("catalogue_round_trip");
  const std::string path = Write(dir / "c.yaml", shipped.ToYaml());
  const Catalogue again = Catalogue::Load(path);
  ASSERT_EQ(again.entries().size(), shipped.entries().size());
  for (std::size_t i = 0; i < again.entries().size(); ++i) {
    const CatalogueEntry& a = shipped.entries()[i];
    const CatalogueEntry& b = again.entries()[i];
    EXPECT_THAT(EntryDifferences(a, b), ::testing::IsEmpty()) << a.name;
    // Fields outside the table's own view: the paths, colours and soft copies it derives.
    EXPECT_EQ(a.mesh_path, b.mesh_path);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.grasp.p_OT, b.grasp.p_OT);
    EXPECT_EQ(a.soft.has_value(), b.soft.has_value());
    if (a.soft) {
      EXPECT_EQ(a.soft->youngs_modulus_pa, b.soft->youngs_modulus_pa);
      EXPECT_EQ(a.soft->max_compression, b.soft->max_compression);
      EXPECT_EQ(a.soft->mass_kg, b.soft->mass_kg);
    }
  }
  EXPECT_EQ(again.ToYaml(), shipped.ToYaml());
}

}  // namespace
}  // namespace nasgrasp
