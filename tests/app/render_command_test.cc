// End-to-end test of `nasgrasp render`: the files a user gets and what they contain.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

int RunNasgrasp(const std::string& args) {
  const std::string command =
      std::string(NASGRASP_BINARY_DIR) + "/nasgrasp " + args + " > /dev/null 2>&1";
  return WEXITSTATUS(std::system(command.c_str()));
}

TEST(RenderCommandTest, WritesEveryFileWithConsistentContent) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_render_command_test";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunNasgrasp("render --object box --object-pose 0.5,0,0.3 --out " + dir.string()), 0);
  for (const char* name : {"rgb.png", "depth.tiff", "depth_vis.png", "mask.png", "labels.json",
                           "camera.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  const cv::Mat rgb = cv::imread((dir / "rgb.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread((dir / "depth.tiff").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat mask = cv::imread((dir / "mask.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(depth.type(), CV_32FC1);
  EXPECT_EQ(mask.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 640);
  ASSERT_EQ(depth.rows, 480);

  std::ifstream labels_file(dir / "labels.json");
  const auto labels = nlohmann::json::parse(labels_file);
  EXPECT_EQ(labels["1"], "table");
  const int centre_id = mask.at<std::uint16_t>(240, 320);
  EXPECT_EQ(labels[std::to_string(centre_id)], "box");  // bodies carry the object's name
  // The cube's top face: 0.70 m camera height minus 5 cm.
  EXPECT_NEAR(depth.at<float>(240, 320), 0.65, 0.001);

  std::ifstream camera_file(dir / "camera.json");
  const auto camera = nlohmann::json::parse(camera_file);
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy", "near", "far", "X_WC"}) {
    EXPECT_TRUE(camera.contains(key)) << key;
  }
  EXPECT_NEAR(camera["X_WC"][2][3].get<double>(), 0.70, 1e-9);  // row-major: z translation
  std::filesystem::remove_all(dir);
}

TEST(RenderCommandTest, MissingOutFlagFails) {
  EXPECT_NE(RunNasgrasp("render --object box"), 0);
}

}  // namespace
