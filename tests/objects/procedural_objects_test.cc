#include "objects/procedural_objects.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "sim/physics/mass_properties.h"

namespace nasgrasp {
namespace {

// Every edge of a closed mesh belongs to exactly two triangles, once in each direction.
bool IsClosed(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) ++edges[{mesh.indices[t + k], mesh.indices[t + (k + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    if (count != 1 || edges.count({edge.second, edge.first}) == 0) return false;
  }
  return !edges.empty();
}

TEST(ProceduralObjectsTest, EveryFamilyBuildsValidClosedMeshesOfTheStatedSizes) {
  const auto& families = ProceduralFamilies();
  ASSERT_EQ(families.size(), 12u);
  std::map<std::string, int> seen;
  for (int index = 0; index < 12 * 8; ++index) {
    const ProceduralObject o = MakeProceduralObject(3, index);
    ++seen[o.family];
    EXPECT_EQ(o.family, families[index % 12]);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
    for (const auto& part : o.parts) {
      EXPECT_TRUE(IsClosed(part)) << o.name;
      EXPECT_GT(ComputeMassProperties({part}).volume_m3, 0.0) << o.name;
      lo = lo.cwiseMin(part.Min());
      hi = hi.cwiseMax(part.Max());
    }
    EXPECT_NEAR(lo.z(), 0.0f, 1e-6f) << o.name;
    EXPECT_GE((hi - lo).maxCoeff(), 0.015f) << o.name;
    EXPECT_LE((hi - lo).maxCoeff(), 0.2001f) << o.name;
    EXPECT_GE(o.mass_kg, 0.01);
    EXPECT_LE(o.mass_kg, 0.8);
    EXPECT_GE(o.friction, 0.4);
  }
  EXPECT_EQ(seen.size(), 12u);
}

TEST(ProceduralObjectsTest, AnObjectIsTheSameForItsSeedAndIndexAndAThousandAreDistinct) {
  const ProceduralObject a = MakeProceduralObject(5, 17), b = MakeProceduralObject(5, 17);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) EXPECT_EQ(a.parts[i].vertices, b.parts[i].vertices);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_NE(MakeProceduralObject(6, 17).parts[0].vertices, a.parts[0].vertices);
  std::set<std::tuple<int, int, int, int>> shapes;  // bounding box to 0.1 mm and mass to 0.1 g
  for (int index = 0; index < 1000; ++index) {
    const ProceduralObject o = MakeProceduralObject(1, index);
    Eigen::Vector3f hi = -Eigen::Vector3f::Constant(1e9f);
    for (const auto& part : o.parts) hi = hi.cwiseMax(part.Max());
    shapes.insert({int(hi.x() * 1e4f), int(hi.y() * 1e4f), int(hi.z() * 1e4f), int(o.mass_kg * 1e4)});
  }
  EXPECT_EQ(shapes.size(), 1000u);
}

TEST(ProceduralObjectsTest, SavedObjectsLoadBackTheSameEveryTime) {
  const std::string dir = ::testing::TempDir() + "/procedural_objects_test";
  std::filesystem::remove_all(dir);
  for (int index : {0, 7, 9, 10, 11}) {
    const ProceduralObject o = MakeProceduralObject(2, index);
    const std::string yaml = SaveProceduralObject(o, dir);
    const ProceduralObject back = LoadProceduralObject(yaml), again = LoadProceduralObject(yaml);
    EXPECT_EQ(back.name, o.name);
    EXPECT_EQ(back.family, o.family);
    EXPECT_EQ(back.index, o.index);
    EXPECT_EQ(back.seed, o.seed);
    EXPECT_EQ(back.mass_kg, o.mass_kg);
    EXPECT_EQ(back.friction, o.friction);
    EXPECT_EQ(back.rgba, o.rgba);
    ASSERT_EQ(back.parts.size(), o.parts.size()) << o.name;
    for (std::size_t i = 0; i < o.parts.size(); ++i) {
      EXPECT_EQ(back.parts[i].vertices, again.parts[i].vertices) << o.name;
      EXPECT_LT((back.parts[i].Min() - o.parts[i].Min()).norm(), 1e-6f) << o.name;
      EXPECT_LT((back.parts[i].Max() - o.parts[i].Max()).norm(), 1e-6f) << o.name;
      EXPECT_NEAR(ComputeMassProperties({back.parts[i]}).volume_m3, ComputeMassProperties({o.parts[i]}).volume_m3,
                  1e-12);
    }
  }
}

TEST(ProceduralObjectsTest, AMalformedObjectFileNamesTheFileAndField) {
  const std::string dir = ::testing::TempDir() + "/procedural_objects_bad";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/bad.yaml";
  {
    std::ofstream out(path);
    out << "name: bad\nfamily: box\nseed: 1\nindex: 0\nmass_kg: -2\nfriction: 0.5\nrgba: [1, 1, 1, 1]\n";
  }
  try {
    LoadProceduralObject(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mass_kg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nasgrasp
