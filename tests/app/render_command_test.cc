// End-to-end test of `nasgrasp render`: the files a user gets and what they contain.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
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

// One render of the box at (0.5, 0) with extra flags into its own folder.
struct Frame {
  cv::Mat rgb, depth, mask;
  nlohmann::json camera;
};

Frame RenderBox(const std::filesystem::path& root, const std::string& name, const std::string& flags) {
  const auto dir = root / name;
  EXPECT_EQ(RunNasgrasp("render --object box --object-pose 0.5,0,0.3 " + flags + " --out " + dir.string()), 0) << flags;
  Frame f;
  f.rgb = cv::imread((dir / "rgb.png").string(), cv::IMREAD_UNCHANGED);
  f.depth = cv::imread((dir / "depth.tiff").string(), cv::IMREAD_UNCHANGED);
  f.mask = cv::imread((dir / "mask.png").string(), cv::IMREAD_UNCHANGED);
  std::ifstream camera_file(dir / "camera.json");
  f.camera = nlohmann::json::parse(camera_file);
  return f;
}

int Differing(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::compare(a.reshape(1), b.reshape(1), diff, cv::CMP_NE);
  return cv::countNonZero(diff);
}

int Holes(const cv::Mat& depth) { return cv::countNonZero(depth <= 0.0f); }

// Every option of `render` changes what it should and nothing else: the camera flags move the
// camera, the sensor flags change the depth and not the colour, the look flags the colour and not
// the depth, the object flags the object.
TEST(RenderCommandTest, EachOptionChangesWhatItShould) {
  const auto root = std::filesystem::temp_directory_path() / ("nasgrasp_render_options_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const Frame plain = RenderBox(root, "plain", "");
  ASSERT_FALSE(plain.depth.empty());
  EXPECT_EQ(Holes(plain.depth), 0);  // the table fills the default view

  // Camera: --camera sets the position; the oblique preset tilts the optical axis 35 degrees.
  const Frame high = RenderBox(root, "high", "--camera 0.5,0,0.9");
  EXPECT_NEAR(high.camera["X_WC"][2][3].get<double>(), 0.9, 1e-9);
  EXPECT_NEAR(high.depth.at<float>(240, 320), 0.85, 0.001);  // the 5 cm cube's top
  const Frame oblique = RenderBox(root, "oblique", "--camera-preset oblique_d435");
  EXPECT_NEAR(-oblique.camera["X_WC"][2][2].get<double>(), std::cos(35.0 * M_PI / 180.0), 1e-6);
  // The Cornell view (55 degrees) sees past the table's far edge, where nothing returns until
  // the room's floor and walls are there.
  const Frame cornell = RenderBox(root, "cornell", "--camera-preset cornell_kinect");
  EXPECT_GT(Holes(cornell.depth), 10000);
  EXPECT_EQ(Holes(RenderBox(root, "room", "--camera-preset cornell_kinect --room").depth), 0);

  // Sensor: noise changes the depth (with edge holes) and not the colour; the seed draws it.
  const Frame noisy = RenderBox(root, "noisy", "--noise --seed 1");
  EXPECT_GT(Differing(noisy.depth, plain.depth), 100000);
  EXPECT_GT(Holes(noisy.depth), 0);
  EXPECT_EQ(Differing(noisy.rgb, plain.rgb), 0);
  EXPECT_EQ(Differing(RenderBox(root, "noisy_again", "--noise --seed 1").depth, noisy.depth), 0);
  EXPECT_GT(Differing(RenderBox(root, "noisy_seed2", "--noise --seed 2").depth, noisy.depth), 100000);
  // The Kinect-like sensor leaves projector shadows beside the box; --filled inpaints every hole.
  const Frame kinect = RenderBox(root, "kinect", "--kinect");
  EXPECT_GT(Holes(kinect.depth), Holes(noisy.depth));
  EXPECT_EQ(Holes(RenderBox(root, "filled", "--kinect --filled").depth), 0);
  // A transparent box returns the table behind it or nothing, never its own top.
  const Frame glass = RenderBox(root, "glass", "--transparent");
  EXPECT_GT(std::abs(glass.depth.at<float>(240, 320) - 0.65f), 0.02f);

  // Look: shadows, the realistic look and a look file change the colour, never the depth.
  for (const auto& [name, flags] : {std::pair<const char*, const char*>{"shadows", "--shadows"},
                                     {"realistic", "--look realistic"}}) {
    const Frame looked = RenderBox(root, name, flags);
    EXPECT_GT(Differing(looked.rgb, plain.rgb), 1000) << flags;
    EXPECT_EQ(Differing(looked.depth, plain.depth), 0) << flags;
  }
  std::ofstream(root / "hue.yaml") << "{object_hue_turn_deg: 120}\n";
  const Frame turned = RenderBox(root, "hue", "--look " + (root / "hue.yaml").string());
  const cv::Vec3b before = plain.rgb.at<cv::Vec3b>(240, 320), after = turned.rgb.at<cv::Vec3b>(240, 320);
  // rgb.png is stored as OpenCV reads it (B, G, R); a 120-degree turn moves red to green,
  // green to blue and blue to red.
  EXPECT_NEAR(after[1], before[2], 1.0);
  EXPECT_NEAR(after[0], before[1], 1.0);
  EXPECT_NEAR(after[2], before[0], 1.0);
  std::ofstream(root / "bad.yaml") << "{object_gloss: 3}\n";
  EXPECT_NE(RunNasgrasp("render --object box --look " + (root / "bad.yaml").string() + " --out " +
                        (root / "bad").string()), 0);

  // Object: --size makes a 10 cm cube, whose top is 5 cm nearer.
  const Frame big = RenderBox(root, "big", "--size 0.1,0.1,0.1");
  EXPECT_NEAR(big.depth.at<float>(240, 320), 0.60, 0.001);
  std::filesystem::remove_all(root);
}

}  // namespace
