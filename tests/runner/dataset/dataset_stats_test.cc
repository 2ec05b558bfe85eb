// `nasgrasp dataset stats`: the counts agree with the files a small generated dataset holds,
// the JSON carries every field, and the two pictures are written, the contact sheet showing the
// objects under their grasps rather than a mass of rectangles; a missing image is named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "model/grasp_dataset.h"
#include "runner/dataset/dataset_generator.h"
#include "runner/dataset/dataset_stats.h"
#include "tests/support/small_dataset.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

int CountLines(const fs::path& path) {
  std::ifstream file(path);
  int n = 0;
  for (std::string line; std::getline(file, line);) n += !line.empty();
  return n;
}

// Two scenes (seed 11: a single object and a pile), written once per test process: ctest runs
// each test in a process of its own, in parallel, so the folder carries the process id.
const fs::path& SmallDataset() {
  static const fs::path dir = [] {
    const fs::path out = fs::temp_directory_path() / ("nasgrasp_stats_data_" + std::to_string(::getpid()));
    fs::remove_all(out);
    GenerateDataset(testing::SmallDatasetConfig(out.string()), 2);
    return out;
  }();
  return dir;
}

TEST(DatasetStatsTest, CountsAgreeWithTheFiles) {
  const fs::path& dir = SmallDataset();
  const auto refs = IndexDataset("sim:" + dir.string());
  ASSERT_EQ(refs.size(), 2u);
  long positives = 0, attempts = 0;
  for (const auto& ref : refs) {
    positives += CountLines(ref.grasps_path);
    const std::string grasps = ref.grasps_path;
    attempts += CountLines(grasps.substr(0, grasps.size() - 11) + "_attempts.csv") - 1;  // less the header
  }
  const DatasetStats stats = ComputeDatasetStats(dir.string());
  EXPECT_EQ(stats.scenes, 2);
  EXPECT_EQ(stats.failed_scenes, 0);
  EXPECT_EQ(stats.positives, positives);
  EXPECT_EQ(stats.attempts, attempts);
  EXPECT_LE(stats.successes, stats.executed);
  EXPECT_LE(stats.executed, stats.attempts);
  EXPECT_DOUBLE_EQ(stats.positives_mean, positives / 2.0);
  ASSERT_EQ(stats.scene_stems.size(), 2u);
  ASSERT_EQ(stats.positives_per_image.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {  // what the pictures draw, scene by scene
    EXPECT_EQ(stats.positives_per_image[i], CountLines(stats.scene_stems[i] + "_grasps.txt")) << stats.scene_stems[i];
  }
  EXPECT_EQ(stats.experiment_objects, 0);
  int in_families = 0;
  for (const auto& [family, n] : stats.families) in_families += n;
  EXPECT_EQ(in_families, stats.objects);
  EXPECT_GE(stats.objects, 2);

  const nlohmann::json j = nlohmann::json::parse(DatasetStatsJson(stats));
  for (const char* key : {"scenes", "failed_scenes", "piles", "objects", "experiment_objects", "families", "presets",
                          "attempts", "executed", "successes", "positives", "positives_per_image"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["positives"].get<long>(), positives);
  EXPECT_DOUBLE_EQ(j["positives_per_image"]["mean"].get<double>(), positives / 2.0);
}

TEST(DatasetStatsTest, TheContactSheetShowsTheObjectsUnderTheirGrasps) {
  const fs::path& dir = SmallDataset();
  const fs::path out = fs::temp_directory_path() / "nasgrasp_stats_pictures";
  fs::remove_all(out);
  const auto [histogram, sheet_path] = WriteDatasetPictures(ComputeDatasetStats(dir.string()), out.string());
  EXPECT_EQ(cv::imread(histogram).size(), cv::Size(640, 360));
  const cv::Mat sheet = cv::imread(sheet_path);
  ASSERT_EQ(sheet.size(), cv::Size(5 * 256, 5 * 192));
  // The first tile (the first scene by path) has its rectangles in the labels' green
  // (0, 200, 0): some are drawn, but few enough that most of the tile is the scene.
  const cv::Mat tile = sheet(cv::Rect(0, 18, 256, 192 - 18));
  cv::Mat green;
  cv::inRange(tile, cv::Scalar(0, 150, 0), cv::Scalar(90, 255, 90), green);
  const double share = cv::countNonZero(green) / double(tile.total());
  EXPECT_GT(share, 0.002);
  EXPECT_LT(share, 0.10);
  // An empty tile stays the sheet's background.
  const cv::Mat empty = sheet(cv::Rect(4 * 256, 4 * 192, 256, 192));
  EXPECT_EQ(cv::countNonZero(empty.reshape(1) != 40), 0);
}

TEST(DatasetStatsTest, ATileIsCroppedAroundItsGraspsInsideTheImage) {
  const cv::Size image(640, 480);
  EXPECT_EQ(ContactSheetCrop({}, image), cv::Rect(0, 0, 640, 480));
  GraspRectangle g;
  g.u = 320, g.v = 240, g.angle_rad = 0.3, g.opening_px = 60, g.jaw_px = 20;
  const cv::Rect centre = ContactSheetCrop({g}, image);
  EXPECT_EQ(centre.width, 160);  // a quarter of the image at the least
  EXPECT_EQ(centre.height, 120);
  EXPECT_NEAR(centre.x + centre.width / 2, 320, 1);
  EXPECT_NEAR(centre.y + centre.height / 2, 240, 1);
  g.u = 630, g.v = 5;  // in a corner: the crop stays inside the image and holds every corner
  GraspRectangle far = g;
  far.u = 400, far.v = 100;
  const cv::Rect corner = ContactSheetCrop({g, far}, image);
  EXPECT_EQ(corner & cv::Rect(0, 0, 640, 480), corner);
  for (const auto& r : {g, far}) {
    for (const Point2& c : r.Corners()) {
      if (c.u >= 0 && c.u < 640 && c.v >= 0 && c.v < 480) EXPECT_TRUE(corner.contains(cv::Point(int(c.u), int(c.v))));
    }
  }
  EXPECT_NEAR(double(corner.width) / corner.height, 4.0 / 3.0, 0.02);
}

TEST(DatasetStatsTest, AHundredAndFiftyPositivesStillLeaveTheObjectVisible) {
  const fs::path copy = fs::temp_directory_path() / "nasgrasp_stats_dense";
  fs::remove_all(copy);
  fs::copy(SmallDataset(), copy, fs::copy_options::recursive);
  for (const auto& ref : IndexDataset("sim:" + copy.string())) {
    const std::vector<GraspRectangle> labelled = ReadJacquardGrasps(ref.grasps_path);
    ASSERT_FALSE(labelled.empty()) << ref.id;
    std::vector<GraspRectangle> grasps;
    for (int i = 0; i < 150; ++i) {  // a Jacquard-dense file: a grasp turned and moved about
      GraspRectangle g = labelled.front();
      g.angle_rad = -M_PI / 2 + (i + 0.5) * M_PI / 150;
      g.u += 12.0 * std::sin(0.7 * i), g.v += 12.0 * std::cos(1.3 * i);
      grasps.push_back(g);
    }
    WriteJacquardGrasps(ref.grasps_path, grasps);
  }
  const auto pictures = WriteDatasetPictures(ComputeDatasetStats(copy.string()), (copy / "_stats").string());
  const cv::Mat tile = cv::imread(pictures.second)(cv::Rect(0, 18, 256, 192 - 18));
  cv::Mat green;
  cv::inRange(tile, cv::Scalar(0, 150, 0), cv::Scalar(90, 255, 90), green);
  // 0.05 with 8 of them drawn, 0.22 with all 150.
  EXPECT_LT(cv::countNonZero(green) / double(tile.total()), 0.10);
}

TEST(DatasetStatsTest, AMissingImageIsNamed) {
  const fs::path copy = fs::temp_directory_path() / "nasgrasp_stats_broken";
  fs::remove_all(copy);
  fs::copy(SmallDataset(), copy, fs::copy_options::recursive);
  const auto refs = IndexDataset("sim:" + copy.string());
  ASSERT_FALSE(refs.empty());
  const std::string grasps = refs[0].grasps_path;
  const std::string rgb = grasps.substr(0, grasps.size() - 11) + "_RGB.png";
  ASSERT_TRUE(fs::exists(rgb));
  { std::ofstream(rgb, std::ios::trunc) << "not a png"; }
  try {  // one draw (each costs about a second): the error's type and its message
    WriteDatasetPictures(ComputeDatasetStats(copy.string()), (copy / "_stats").string());
    ADD_FAILURE() << "a broken image was drawn without an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(rgb));
  }
}

TEST(DatasetStatsTest, AFolderThatIsNoDatasetIsRefusedByName) {
  const fs::path missing = fs::temp_directory_path() / "nasgrasp_stats_missing";
  fs::remove_all(missing);
  const auto stats = [&] { ComputeDatasetStats(missing.string()); };
  EXPECT_THROW(stats(), std::runtime_error);
  EXPECT_THAT(testing::ErrorOf(stats), ::testing::HasSubstr(missing.string() + ": no such folder"));
  const fs::path empty = fs::temp_directory_path() / "nasgrasp_stats_empty";
  fs::remove_all(empty);
  fs::create_directories(empty);
  EXPECT_THROW(ComputeDatasetStats(empty.string()), std::runtime_error);
  // A dataset started but with no scene finished yet has its _dataset.yaml: zero scenes.
  { std::ofstream(empty / "_dataset.yaml") << "seed: 1\n"; }
  EXPECT_EQ(ComputeDatasetStats(empty.string()).scenes, 0);
}

}  // namespace
}  // namespace nasgrasp
