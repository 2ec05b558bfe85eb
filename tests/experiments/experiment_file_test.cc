// Experiment files: the shipped ones load; a malformed file, unknown objects and detectors, a
// missing model file and impossible poses are all rejected at once, naming the file and field.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/experiment_file.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::ErrorOf;

std::string Write(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ExperimentFileTest, RandomPosesAreDeterministicAndInRange) {
  const std::string path = Write("exp_ok.yaml", R"(name: t
seed: 7
detector: {baseline: antipodal}
objects:
  - {name: box, poses: random, count: 5, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [0, 1]}
  - {name: mug, poses: [[0.5, 0.0, 0.3], [0.52, 0.01, 1.0]]}
trial: {force_limit_n: 20}
)");
  const Experiment a = LoadExperiment(path), b = LoadExperiment(path);
  ASSERT_EQ(a.objects.size(), 2u);
  ASSERT_EQ(a.objects[0].poses.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(a.objects[0].poses[k].x, b.objects[0].poses[k].x);
    EXPECT_GE(a.objects[0].poses[k].x, 0.45);
    EXPECT_LE(a.objects[0].poses[k].yaw, 1.0);
  }
  EXPECT_EQ(a.TrialCount(), 7);
  EXPECT_EQ(a.trial.robot.gripper.force_limit_n, 20.0);
  EXPECT_EQ(a.detectors[0].name, "antipodal");
  EXPECT_NE(ResolvedYaml(a).find("poses"), std::string::npos);
}

TEST(ExperimentFileTest, EveryProblemIsNamedWithTheFileAndField) {
  const std::string path = Write("exp_bad.yaml", R"(name: bad
detectors:
  - {name: a, model: no_such_model.pt}
  - {name: b, baseline: oracle}
objects:
  - {name: teapot, count: 3}
  - {name: box, poses: [[3.0, 0.0, 0.0]]}
trial: {force_limit_n: -1, lift: 0.2}
)");
  const std::string message = ErrorOf([&] { LoadExperiment(path); });
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("detectors[0].model: no such model file"));
  EXPECT_THAT(message, HasSubstr("detectors[1].baseline: unknown baseline 'oracle' (valid: antipodal, hint)"));
  EXPECT_THAT(message, HasSubstr("objects[0].name: unknown object 'teapot' (valid: box, cylinder, sphere, carton"));
  EXPECT_THAT(message, HasSubstr("objects[1].poses[0]: impossible pose"));
  EXPECT_THAT(message, HasSubstr("trial.force_limit_n: must be positive"));
  EXPECT_THAT(message, HasSubstr("trial.lift: unknown field (valid: approach_height_m"));
}

TEST(ExperimentFileTest, MalformedYamlNamesTheLine) {
  const std::string path = Write("exp_malformed.yaml", "name: x\nobjects: [\n");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(path); }), HasSubstr("malformed YAML at line"));
}

TEST(ExperimentFileTest, ShippedExperimentsLoad) {
  for (const char* name : {"targets", "distractors", "deformables", "unseen", "compare"}) {
    const fs::path path = fs::path(NASGRASP_SOURCE_ROOT) / "experiments" / (std::string(name) + ".yaml");
    EXPECT_EQ(ErrorOf([&] { LoadExperiment(path.string()); }), "") << name;
  }
  EXPECT_EQ(LoadExperiment((fs::path(NASGRASP_SOURCE_ROOT) / "experiments/deformables.yaml").string()).TrialCount(), 50);
}

}  // namespace
}  // namespace nasgrasp
