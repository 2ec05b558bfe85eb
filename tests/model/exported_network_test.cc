// Networks exported by other people: the TorchScript and ONNX files that examples/export_networks.py
// makes give the PyTorch model's own maps on its fixed input (an independent reference: the
// Python model), a tuple of maps and one 4-channel tensor both; the conventions' input
// preparation and map decoding on hand-made images; bad files named in the error.
// The export needs Debian's python3-torch (scripts/install-deps.sh); without it those tests skip.

#include "model/exported_network.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "model/preprocess.h"
#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using testing::ErrorOf;

// The export, once per test program, into a private folder.
const std::string& ExportDir() {
  static const std::string dir = [] {
    if (testing::PythonWithTorch().empty()) return std::string();
    char name[] = "/tmp/nasgrasp-export-test-XXXXXX";
    const std::string d = mkdtemp(name);
    const std::string problem = testing::ExportExampleNetworks(d);
    if (!problem.empty()) ADD_FAILURE() << "examples/export_networks.py failed:\n" << problem;
    return d;
  }();
  return dir;
}

std::vector<float> ReadFloats(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<float> v(fs::file_size(path) / sizeof(float));
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  return v;
}

// Largest |exported - python| over every map value on the reference input.
double MaxDifference(ExportedNetwork& network, const std::string& name) {
  const fs::path dir = ExportDir();
  const auto ref = nlohmann::json::parse(std::ifstream(dir / (name + ".reference.json")));
  std::vector<long> shape = ref["input_shape"].get<std::vector<long>>();
  std::vector<float> input = ReadFloats(dir / ref["input"].get<std::string>());
  const std::vector<float> expected = ReadFloats(dir / ref["maps"].get<std::string>());
  const auto maps = network.Run(torch::from_blob(input.data(), shape, torch::kFloat32));
  std::size_t n = 0;
  double worst = 0.0;
  for (const auto& m : maps) {
    for (float x : m.data) {
      if (n >= expected.size()) return INFINITY;
      worst = std::max(worst, static_cast<double>(std::abs(x - expected[n++])));
    }
  }
  return n == expected.size() ? worst : INFINITY;
}

class ExportedFiles : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (ExportDir().empty()) GTEST_SKIP() << "no /usr/bin/python3 with torch, numpy and cv2 (scripts/install-deps.sh)";
    if (!fs::exists(fs::path(ExportDir()) / (GetParam() + ".pt"))) {
      GTEST_SKIP() << GetParam() << " not exported (its weights are in ../shared, absent here)";
    }
  }
  std::string File(const char* ext) const { return (fs::path(ExportDir()) / (GetParam() + ext)).string(); }
};

TEST_P(ExportedFiles, TorchScriptGivesThePythonModelsMaps) {
  const auto network = LoadTorchScriptNetwork(File(".pt"));
  EXPECT_LT(MaxDifference(*network, GetParam()), 1e-4);
}

TEST_P(ExportedFiles, OnnxGivesThePythonModelsMaps) {
  const auto network = LoadOnnxNetwork(File(".onnx"));
  EXPECT_LT(MaxDifference(*network, GetParam()), 1e-4);
}

// grconvnet_style returns one [1,4,H,W] tensor, ggcnn_random and ggcnn_cornell a tuple of four.
INSTANTIATE_TEST_SUITE_P(Networks, ExportedFiles, ::testing::Values("grconvnet_style", "ggcnn_random", "ggcnn_cornell"));

TEST(ExportedNetwork, BadFilesAreNamed) {
  const fs::path bad = fs::temp_directory_path() / "nasgrasp_not_a_network.pt";
  std::ofstream(bad) << "not a network";
  EXPECT_NE(ErrorOf([&] { LoadTorchScriptNetwork(bad.string()); }).find(bad.string() + ": cannot load as TorchScript"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { LoadOnnxNetwork(bad.string()); }).find(bad.string() + ": OpenCV cannot read it as ONNX"),
            std::string::npos);
  fs::remove(bad);
}

FloatImage Constant(float value, int size = 4) { return FloatImage{size, size, std::vector<float>(size * size, value)}; }

TEST(DecodeMaps, ReordersAndTurnsAnAngleIntoCosSin) {
  MapOutputConfig output;
  output.order = {"width", "angle", "quality"};
  output.angle_encoding = "angle";
  output.quality_activation = "sigmoid";
  const GraspMaps maps = DecodeMaps({Constant(0.4f), Constant(0.3f), Constant(0.0f)}, output);
  EXPECT_NEAR(maps.quality[0][0][1][2].item<float>(), 0.5, 1e-6);  // sigmoid(0)
  EXPECT_NEAR(maps.cos2[0][0][0][0].item<float>(), std::cos(0.6), 1e-6);
  EXPECT_NEAR(maps.sin2[0][0][0][0].item<float>(), std::sin(0.6), 1e-6);
  EXPECT_NEAR(maps.width[0][0][3][3].item<float>(), 0.4, 1e-6);
}

TEST(DecodeMaps, WrongCountOrSizesAreReported) {
  const MapOutputConfig output;
  EXPECT_NE(ErrorOf([&] { DecodeMaps({Constant(0), Constant(0), Constant(0)}, output); })
                .find("returned 3 maps, its output order names 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { DecodeMaps({Constant(0), Constant(0), Constant(0), Constant(0, 5)}, output); })
                .find("differ in size"),
            std::string::npos);
}

TEST(PrepareMapInput, MeanSubtractClipInMillimetresAndChannelOrder) {
  cv::Mat depth(8, 8, CV_32FC1, cv::Scalar(0.700f));
  depth(cv::Rect(0, 0, 8, 4)).setTo(0.699f);  // half the crop 1 mm nearer
  cv::Mat rgb(8, 8, CV_8UC3, cv::Scalar(255, 0, 51));
  MapInputConfig input;
  input.size = 8;
  input.channels = {"b", "depth", "r"};
  input.depth_units = "mm";
  input.rgb_mean_mode = "none";
  const torch::Tensor x = PrepareMapInput(rgb, depth, CropBox{0, 0, 8}, input);  // [1,3,8,8]
  ASSERT_EQ(x.size(1), 3);
  EXPECT_NEAR(x[0][0][0][0].item<float>(), 0.2, 1e-6);   // b = 51 / 255
  EXPECT_NEAR(x[0][1][0][0].item<float>(), -0.5, 1e-3);  // 1 mm nearer than the 0.5 mm mean offset
  EXPECT_NEAR(x[0][1][7][7].item<float>(), 0.5, 1e-3);
  EXPECT_NEAR(x[0][2][3][3].item<float>(), 1.0, 1e-6);   // r = 255 / 255
  input.depth_units = "m";  // the same depth in metres: -0.0005 and +0.0005
  EXPECT_NEAR(PrepareMapInput(rgb, depth, CropBox{0, 0, 8}, input)[0][1][7][7].item<float>(), 0.0005, 1e-6);
}

TEST(PrepareMapInput, MinmaxAndTheImageMeanOfRgb) {
  cv::Mat depth(4, 4, CV_32FC1, cv::Scalar(0.8f));
  depth.at<float>(1, 1) = 0.6f;
  cv::Mat rgb(4, 4, CV_8UC3, cv::Scalar(0, 0, 0));
  rgb.at<cv::Vec3b>(0, 0) = {255, 255, 255};
  MapInputConfig input = MapPreset("grconvnet").input;
  input.size = 4;
  input.depth_normalisation = "minmax";
  const torch::Tensor x = PrepareMapInput(rgb, depth, CropBox{0, 0, 4}, input);  // depth, r, g, b
  EXPECT_NEAR(x[0][0][1][1].item<float>(), 0.0, 1e-6);  // the nearest point
  EXPECT_NEAR(x[0][0][3][3].item<float>(), 1.0, 1e-6);
  EXPECT_NEAR(x[0][1][0][0].item<float>(), 1.0 - 1.0 / 16, 1e-6);  // minus the crop's mean
  EXPECT_NEAR(x[0][3][2][2].item<float>(), -1.0 / 16, 1e-6);
}

TEST(MapPreset, PublishedConventionsAndUnknownNames) {
  const MapConventions gg = MapPreset("ggcnn");
  EXPECT_EQ(gg.input.size, 300);
  EXPECT_EQ(gg.input.channels, std::vector<std::string>{"depth"});
  EXPECT_EQ(gg.input.depth_normalisation, "mean_subtract_clip");
  EXPECT_EQ(gg.output.width_scale_px, 150.0);
  const MapConventions gr = MapPreset("grconvnet");
  EXPECT_EQ(gr.input.channels, (std::vector<std::string>{"depth", "r", "g", "b"}));
  EXPECT_EQ(gr.input.rgb_mean_mode, "image");
  EXPECT_NE(ErrorOf([] { MapPreset("yolo"); }).find("valid: ggcnn, grconvnet"), std::string::npos);
}

}  // namespace
}  // namespace nasgrasp
