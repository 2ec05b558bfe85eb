// A user's 6 cm sphere mesh through the command line: `nasgrasp objects check --mesh` settles it,
// and the antipodal baseline picks it up in at least 8 of 10 random poses. The mesh is
// generated here (a 40 x 20 UV sphere written as STL), not shipped.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/physics/primitive_object.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using nasgrasp::testing::RunNasgrasp;

TEST(UserSphereMeshTest, SettlesAndTheAntipodalBaselinePicksItUp) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_user_sphere";
  fs::remove_all(dir);
  fs::create_directories(dir);
  PrimitiveObjectSpec sphere = DefaultPrimitive("sphere");  // 6 cm
  WriteStl((dir / "sphere.stl").string(), PrimitiveSurfaceMesh(sphere, 40));

  const auto check = RunNasgrasp("objects check --mesh " + (dir / "sphere.stl").string() + " --scale 1 --mass 0.1 --json");
  ASSERT_EQ(check.exit_code, 0) << check.text;
  const auto report = nlohmann::json::parse(check.text.substr(check.text.find('{')));
  EXPECT_TRUE(report["settled"].get<bool>()) << check.text;

  std::ofstream(dir / "exp.yaml") << "name: user_sphere\nseed: 5\ndetector: {baseline: antipodal}\n"
                                  << "objects:\n  - {name: sphere.stl, mass_kg: 0.1, poses: random, count: 10}\n"
                                  << "outputs: {strips: none}\n";
  const auto run = RunNasgrasp("run " + (dir / "exp.yaml").string() + " --out " + (dir / "out").string() + " --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.text;
  std::ifstream file(dir / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(file);
  EXPECT_GE(summary["successes"].get<int>(), 8) << summary.dump(2);
  RecordProperty("successes_of_10", summary["successes"].get<int>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp
