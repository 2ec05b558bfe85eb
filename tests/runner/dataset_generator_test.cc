// The simulated dataset: two scenes written in Jacquard's format that the loader reads back, every
// successful grasp centred on the object, the same seed giving the same files, and a rerun
// skipping what is done.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/grasp_dataset.h"
#include "runner/dataset_generator.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

DatasetGeneratorConfig Small(const fs::path& out) {
  DatasetGeneratorConfig config;
  config.out_dir = out.string();
  config.scenes = 2;
  config.seed = 11;
  config.candidates = 6;
  return config;
}

TEST(DatasetGeneratorTest, ScenesReadBackWithGraspsOnTheObject) {
  const fs::path a = fs::temp_directory_path() / "nasgrasp_gen_a", b = fs::temp_directory_path() / "nasgrasp_gen_b";
  fs::remove_all(a);
  fs::remove_all(b);
  EXPECT_EQ(GenerateDataset(Small(a), 2), 2);
  EXPECT_EQ(GenerateDataset(Small(b), 1), 2);  // one worker instead of two: same files
  const auto refs = IndexDataset("sim:" + a.string());
  ASSERT_EQ(refs.size(), 2u);
  int attempts = 0;
  for (const auto& ref : refs) {
    const GraspSample s = LoadSample(ref);
    EXPECT_EQ(s.rgb.size(), cv::Size(640, 480));
    ASSERT_FALSE(s.mask.empty());
    for (const auto& g : s.positives) {
      EXPECT_GT(s.mask.at<uchar>(static_cast<int>(std::lround(g.v)), static_cast<int>(std::lround(g.u))), 0)
          << ref.id << " grasp at " << g.u << ", " << g.v;
    }
    const fs::path folder = fs::path(ref.grasps_path).parent_path();
    const std::string stem = fs::path(ref.grasps_path).filename().string();
    const std::string attempts_file = stem.substr(0, stem.size() - 11) + "_attempts.csv";
    const std::string text = ReadAll(folder / attempts_file);
    attempts += static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;
    EXPECT_EQ(ReadAll(ref.grasps_path),
              ReadAll(b / fs::relative(ref.grasps_path, a)));  // deterministic in the seed
  }
  EXPECT_EQ(attempts, 12);
  // A rerun finds everything done.
  const auto before = fs::last_write_time(refs[0].grasps_path);
  EXPECT_EQ(GenerateDataset(Small(a), 2), 2);
  EXPECT_EQ(fs::last_write_time(refs[0].grasps_path), before);
}

TEST(DatasetGeneratorTest, APhysicsBlowUpFailsOnlyItsSceneAndIsNotRetried) {
  const fs::path dir = fs::temp_directory_path() / "nasgrasp_gen_nan";
  fs::remove_all(dir);
  DatasetGeneratorConfig config = Small(dir);
  config.scenes = 3;
  config.inject_nan_scenes = {1};
  EXPECT_EQ(GenerateDataset(config, 2), 3);  // all three are done: two written, one failed
  const auto failed = FailedScenes(config);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0].first, 1);
  EXPECT_NE(failed[0].second.find("not finite"), std::string::npos) << failed[0].second;
  EXPECT_EQ(IndexDataset("sim:" + dir.string()).size(), 2u);
  // A resume does not try the failed scene again.
  const SceneSummary again = GenerateScene(config, 1, nullptr);
  EXPECT_TRUE(again.skipped);
}

TEST(DatasetGeneratorTest, ADatasetReachedThroughSymbolicLinksLoads) {
  const fs::path real = fs::temp_directory_path() / "nasgrasp_gen_real";
  const fs::path linked = fs::temp_directory_path() / "nasgrasp_gen_linked";
  fs::remove_all(real);
  fs::remove_all(linked);
  EXPECT_EQ(GenerateDataset(Small(real), 2), 2);
  // The layout people make by hand: a folder of links to object folders elsewhere.
  fs::create_directories(linked);
  for (const auto& e : fs::directory_iterator(real)) {
    if (e.is_directory() && e.path().filename().string()[0] != '_') {
      fs::create_directory_symlink(e.path(), linked / e.path().filename());
    }
  }
  EXPECT_EQ(IndexDataset("sim:" + linked.string()).size(), 2u);
  fs::remove_all(linked);
  fs::create_directory_symlink(real, linked);  // and the dataset folder itself a link
  EXPECT_EQ(IndexDataset("sim:" + linked.string()).size(), 2u);
  EXPECT_EQ(IndexDataset("jacquard:" + linked.string()).size(), 2u);
}

}  // namespace
}  // namespace nasgrasp
