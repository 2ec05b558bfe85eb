// `dataset generate`'s and `dataset agreement`'s options, each through the command line and each
// checked on what it changes in the folder or the table, against the same command without it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::JsonIn;
using nasgrasp::testing::ReadText;
using nasgrasp::testing::RunNasgrasp;

// Every file of a dataset folder's scenes whose name ends in `suffix`: scene file name -> bytes.
std::map<std::string, std::string> SceneFiles(const fs::path& dataset, const std::string& suffix) {
  std::map<std::string, std::string> files;
  for (const auto& scene : fs::directory_iterator(dataset)) {
    if (!scene.is_directory() || scene.path().filename().string()[0] == '_') continue;
    for (const auto& f : fs::directory_iterator(scene.path())) {
      const std::string name = f.path().filename().string();
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        files[name] = ReadText(f.path());
      }
    }
  }
  return files;
}

int CountFiles(const fs::path& dir, const std::string& extension) {
  int n = 0;
  for (const auto& f : fs::directory_iterator(dir)) n += f.path().extension() == extension;
  return n;
}

class DatasetOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = nasgrasp::testing::FreshTestFolder("nasgrasp_dataset_options_"); }
  void TearDown() override { fs::remove_all(root_); }
  fs::path Dir(const std::string& name) const { return root_ / name; }
  // Four scenes of seed 5 (one single object, then piles and single objects) with `flags`.
  CommandOutput Generate(const std::string& name, const std::string& flags) const {
    return RunNasgrasp("--quiet dataset generate --scenes 4 --seed 5 --candidates 12 --jobs 2 --out " + Dir(name).string() +
                       " " + flags);
  }
  nlohmann::json Stats(const std::string& name) const {
    const auto out = RunNasgrasp("dataset stats --json " + Dir(name).string());
    EXPECT_EQ(out.exit_code, 0) << out.text;
    return JsonIn(out.text);
  }
  fs::path root_;
};

TEST_F(DatasetOptionsTest, GenerateOptions) {
  for (const auto& [name, flags] : std::map<std::string, std::string>{
           {"plain", ""},
           {"textures", "--textures"},
           {"old_rule", "--footprint-filter none --table-band-m 0"},
           {"two_objects", "--objects 2"},
           {"catalogue", "--include-experiment-objects"},
           {"hull", "--hull-fraction 0.3"}}) {
    const auto out = Generate(name, flags);
    ASSERT_EQ(out.exit_code, 0) << name << ": " << out.text;
  }
  const auto plain_rgb = SceneFiles(Dir("plain"), "_RGB.png");
  const auto plain_depth = SceneFiles(Dir("plain"), "_perfect_depth.tiff");
  const auto plain_grasps = SceneFiles(Dir("plain"), "_grasps.txt");
  ASSERT_EQ(plain_rgb.size(), 4u);

  // --textures: every scene's colour image changes; its depth and its labels do not.
  const auto textured_rgb = SceneFiles(Dir("textures"), "_RGB.png");
  ASSERT_EQ(textured_rgb.size(), 4u);
  for (const auto& [name, bytes] : plain_rgb) EXPECT_NE(textured_rgb.at(name), bytes) << name;
  EXPECT_EQ(SceneFiles(Dir("textures"), "_perfect_depth.tiff"), plain_depth);
  EXPECT_EQ(SceneFiles(Dir("textures"), "_grasps.txt"), plain_grasps);
  EXPECT_THAT(ReadText(Dir("textures") / "_dataset.yaml"), HasSubstr("textures: true"));

  // The footprint rule moves the labels, not the scenes; the folder records it, and resuming it
  // under the other rule is refused, naming both fields, before any scene is added.
  EXPECT_EQ(SceneFiles(Dir("old_rule"), "_perfect_depth.tiff"), plain_depth);
  EXPECT_NE(SceneFiles(Dir("old_rule"), "_grasps.txt"), plain_grasps);
  const std::string settings = ReadText(Dir("old_rule") / "_dataset.yaml");
  EXPECT_THAT(settings, HasSubstr("footprint_filter: none"));
  EXPECT_THAT(settings, HasSubstr("table_band_m: 0\n"));
  const auto resumed = RunNasgrasp("--quiet dataset generate --scenes 5 --seed 5 --candidates 12 --out " +
                                   Dir("old_rule").string());
  EXPECT_NE(resumed.exit_code, 0);
  EXPECT_THAT(resumed.text, HasSubstr("footprint_filter"));
  EXPECT_THAT(resumed.text, HasSubstr("table_band_m"));
  EXPECT_EQ(SceneFiles(Dir("old_rule"), "_RGB.png").size(), 4u);
  EXPECT_NE(Generate("refused", "--table-band-m 0.5").exit_code, 0);

  // --objects N: the procedural objects come from the first N (two piles of several objects
  // draw more than two from the thousand).
  EXPECT_LE(CountFiles(Dir("two_objects") / "_objects", ".yaml"), 2);
  EXPECT_GT(CountFiles(Dir("plain") / "_objects", ".yaml"), 2);
  EXPECT_EQ(Stats("two_objects")["objects"].get<int>(), CountFiles(Dir("two_objects") / "_objects", ".yaml"));

  // --hull-fraction: other candidates (some centred off the objects, inside their outlines), so
  // other labels on the same scenes; recorded, 0 in a folder made without it.
  EXPECT_EQ(SceneFiles(Dir("hull"), "_perfect_depth.tiff"), plain_depth);
  EXPECT_NE(SceneFiles(Dir("hull"), "_grasps.txt"), plain_grasps);
  EXPECT_THAT(ReadText(Dir("hull") / "_dataset.yaml"), HasSubstr("hull_fraction: 0.3"));
  EXPECT_THAT(ReadText(Dir("plain") / "_dataset.yaml"), HasSubstr("hull_fraction: 0\n"));
  EXPECT_NE(Generate("refused_hull", "--hull-fraction 1.5").exit_code, 0);

  // --include-experiment-objects: the catalogue's targets and distractors join the draw.
  EXPECT_EQ(Stats("plain")["experiment_objects"], 0);
  EXPECT_GE(Stats("catalogue")["experiment_objects"].get<int>(), 1);
  EXPECT_THAT(ReadText(Dir("catalogue") / "_dataset.yaml"), HasSubstr("include_experiment_objects: true"));
}

TEST_F(DatasetOptionsTest, AgreementOptions) {
  auto agreement = [&](const std::string& flags) {
    const auto out = RunNasgrasp("--quiet dataset agreement --seed 2 --json " + flags);
    EXPECT_EQ(out.exit_code, 0) << out.text;
    return JsonIn(out.text);
  };
  // The trial against itself in place: the same physics, the same outcome, candidate by candidate.
  const auto self = agreement("--scenes 2 --candidates 6 --trial-shift-mm 0");
  EXPECT_EQ(self["second"], "trial moved 0.00 mm");
  ASSERT_GE(self["candidates"].get<int>(), 6);
  EXPECT_EQ(self["agreement"], 1.0);
  for (const auto& row : self["rows"]) EXPECT_EQ(row["trial"], row["labeller"]) << row.dump();
  EXPECT_EQ(agreement("--scenes 1 --candidates 2 --trial-shift-mm 2")["second"], "trial moved 2.00 mm");

  // The footprint options plan the same candidates' TCPs by another rule: without the table band
  // a finger over the bare table keeps its clearance, so some TCPs end higher; without the median
  // the depth's single pixels count (scene 2 of seed 2 moves).
  const std::string set = "--scenes 3 --candidates 10 ";
  const auto plain = agreement(set), no_band = agreement(set + "--table-band-m 0");
  EXPECT_EQ(plain["second"], "labeller");
  ASSERT_EQ(plain["rows"].size(), no_band["rows"].size());
  int higher = 0;
  for (std::size_t i = 0; i < plain["rows"].size(); ++i) {
    EXPECT_EQ(plain["rows"][i]["grasp"], no_band["rows"][i]["grasp"]);
    const double z = plain["rows"][i]["tcp_m"][2].get<double>(), z_no_band = no_band["rows"][i]["tcp_m"][2].get<double>();
    EXPECT_GE(z_no_band, z - 1e-12) << i;
    higher += z_no_band > z + 1e-6;
  }
  EXPECT_GE(higher, 1);
  const auto unfiltered = agreement(set + "--footprint-filter none");
  int moved = 0;
  for (std::size_t i = 0; i < plain["rows"].size() && i < unfiltered["rows"].size(); ++i) {
    moved += plain["rows"][i]["tcp_m"] != unfiltered["rows"][i]["tcp_m"];
  }
  EXPECT_GE(moved, 1);
  const auto refused = RunNasgrasp("dataset agreement --footprint-filter mean");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.text, HasSubstr("--footprint-filter"));
}

}  // namespace
}  // namespace nasgrasp
