// The `clutter:` block of experiment files (experiments/experiment_file.h): the default set is the
// catalogue's rigid targets and distractors, folders become their meshes, it reads back to the
// same experiment, and an impossible workspace, more objects than fit, an unknown or soft set
// member, a crop too small for the workspace and `hint` are all refused, naming the field.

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

const char* kDetectors = "detectors:\n  - {baseline: antipodal}\n";

TEST(ExperimentClutterTest, DefaultsAndReadBack) {
  const std::string path = Write("clutter_ok.yaml", std::string("name: c\nseed: 3\ncrop_size: 288\n") + kDetectors +
                                                        "clutter: {scenario: packed, rounds: 7, seeds: 2}\n");
  const Experiment ex = LoadExperiment(path);
  ASSERT_TRUE(ex.clutter);
  EXPECT_EQ(ex.clutter->scene.kind, "packed");
  EXPECT_EQ(ex.clutter->scene.objects, 5);
  EXPECT_EQ(ex.TrialCount(), 14);
  // The catalogue's 10 targets and 3 distractors, all rigid.
  EXPECT_EQ(ex.clutter->set.size(), 13u);
  EXPECT_THAT(ex.clutter->set, ::testing::Contains("mug"));
  EXPECT_THAT(ex.clutter->set, ::testing::Not(::testing::Contains("sponge")));
  const std::string again = Write("clutter_again.yaml", ResolvedYaml(ex));
  EXPECT_TRUE(ExperimentDifferences(LoadExperiment(again), ex).empty());
  Experiment other = ex;
  other.clutter->scene.workspace_m = 0.25;
  EXPECT_THAT(ExperimentDifferences(ex, other), ::testing::Contains(HasSubstr("clutter.workspace_m")));
}

TEST(ExperimentClutterTest, AFolderOfMeshesServesAsTheSet) {
  const fs::path folder = fs::temp_directory_path() / "nasgrasp_clutter_meshes";
  fs::create_directories(folder);
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "objects/meshes/can.obj", folder / "b_can.obj",
                fs::copy_options::overwrite_existing);
  fs::copy_file(fs::path(NASGRASP_SOURCE_ROOT) / "objects/meshes/carton.obj", folder / "a_carton.obj",
                fs::copy_options::overwrite_existing);
  const std::string path = Write("clutter_folder.yaml", std::string("crop_size: 288\n") + kDetectors +
                                                            "clutter: {set: [" + folder.string() + ", toy_block]}\n");
  const Experiment ex = LoadExperiment(path);
  ASSERT_EQ(ex.clutter->set.size(), 3u);
  EXPECT_EQ(ex.clutter->set[0], (folder / "a_carton.obj").string());
  EXPECT_EQ(ex.clutter->set[1], (folder / "b_can.obj").string());
  EXPECT_EQ(ex.clutter->set[2], "toy_block");
}

TEST(ExperimentClutterTest, ImpossibleClutterIsRefusedNamingTheField) {
  const std::string bad = Write("clutter_bad.yaml", std::string("detectors:\n  - {baseline: hint}\n"
                                                                "  - {model: ../results/models/model_ii.pt}\n") +
                                                        "clutter: {centre: [0.9, 0.3], objects: 20, scale: [1.2, 0.9],\n"
                                                        "          set: [sponge, nothing_like_this]}\n"
                                                        "objects: [{name: box}]\n");
  const std::string e = ErrorOf([&] { LoadExperiment(bad); });
  EXPECT_THAT(e, HasSubstr("clutter.scale: expected [low, high] with low <= high"));
  EXPECT_THAT(e, HasSubstr("clutter.set[0]: 'sponge' is not a rigid mesh object"));
  EXPECT_THAT(e, HasSubstr("clutter.set[1]: "));
  EXPECT_THAT(e, HasSubstr("clutter.centre: a corner of the workspace is off the table or out of reach"));
  EXPECT_THAT(e, HasSubstr("camera: does not see the whole clutter workspace"));
  EXPECT_THAT(e, HasSubstr("detectors[0].baseline: `hint` has no hand-picked grasp in clutter"));
  EXPECT_THAT(e, HasSubstr("objects: a clutter experiment draws its objects from clutter.set"));
  const std::string crowded = Write("clutter_crowded.yaml", std::string("crop_size: 288\n") + kDetectors +
                                                                "clutter: {workspace_m: 0.12, objects: 20, set: [carton]}\n");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(crowded); }), HasSubstr("clutter.objects: 20 objects of at least"));
  const std::string endless = Write("clutter_endless.yaml",
                                    "detectors:\n  - {baseline: antipodal}\n  - {name: b, baseline: antipodal}\n"
                                    "  - {name: c, baseline: antipodal}\n"
                                    "clutter: {rounds: 100000, seeds: 100, set: [carton]}\n");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(endless); }), HasSubstr("clutter.rounds: 30000000 rounds in all"));
  const std::string small_crop = Write("clutter_crop.yaml", "detectors:\n  - {model: " NASGRASP_SOURCE_ROOT
                                                            "/results/models/model_ii.pt}\nclutter: {}\n");
  EXPECT_THAT(ErrorOf([&] { LoadExperiment(small_crop); }),
              HasSubstr("detectors[0].crop: 224 px around the workspace centre cover less than the workspace (264 px)"));
}

}  // namespace
}  // namespace nasgrasp
