#include "model/grasp_network.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.h"

#include <filesystem>
#include <fstream>

#include "model/attention.h"
#include "model/cells.h"
#include "model/flops.h"
#include "model/model_file.h"
#include "model/preprocess.h"

namespace nasgrasp {
namespace {

using ::testing::HasSubstr;

using nasgrasp::testing::ErrorOf;

// Every cell runs forward and backward and keeps (normal, attention) or halves (reduction) the
// spatial size with the documented channel counts.
TEST(CellsTest, EveryCellKeepsOrHalvesTheSizeAndBackpropagates) {
  torch::manual_seed(0);
  const int c = 16;
  auto check = [&](std::shared_ptr<CellImpl> cell, const std::string& name, bool reduction) {
    auto x = torch::randn({2, c, 28, 28}, torch::requires_grad());
    const auto y = cell->forward(x);
    const std::vector<int64_t> expected =
        reduction ? std::vector<int64_t>{2, 2 * c, 14, 14} : std::vector<int64_t>{2, c, 28, 28};
    EXPECT_EQ(y.sizes().vec(), expected) << name;
    y.pow(2).sum().backward();
    ASSERT_TRUE(x.grad().defined()) << name;
    EXPECT_GT(x.grad().abs().sum().item<double>(), 0.0) << name;
    for (const auto& p : cell->parameters()) {
      ASSERT_TRUE(p.grad().defined()) << name << " has a parameter without gradient";
    }
  };
  for (char letter = 'A'; letter <= 'H'; ++letter) check(MakeNormalCell(letter, c), std::string(1, letter), false);
  for (char letter = 'I'; letter <= 'P'; ++letter) check(MakeReductionCell(letter, c), std::string(1, letter), true);
  for (const auto& name : AttentionCellNames()) check(MakeAttentionCell(name, c), name, false);
}

TEST(RscBlockTest, EveryVariantKeepsTheShape) {
  for (const char* variant : {"full", "conv", "swin", "none"}) {
    RscBlock block(32, ParseRscVariant(variant));
    const auto x = torch::randn({1, 32, 14, 21});  // not a multiple of the window: padded
    EXPECT_EQ(block->forward(x).sizes().vec(), x.sizes().vec()) << variant;
  }
}

TEST(GraspNetworkTest, ModelTwoHasAboutPointFourOneMillionParameters) {
  ArchSpec spec;
  auto net = BuildNetwork(spec);
  const int64_t params = CountParameters(*net);
  RecordProperty("model_two_parameters", std::to_string(params));
  EXPECT_NEAR(params, 410000, 0.15 * 410000) << params;
  net->eval();
  torch::NoGradGuard no_grad;
  const auto maps = net->forward(torch::rand({1, 4, 224, 224}));
  for (const auto& m : {maps.quality, maps.cos2, maps.sin2, maps.width}) {
    EXPECT_EQ(m.sizes().vec(), (std::vector<int64_t>{1, 1, 224, 224}));
  }
  EXPECT_GE(maps.quality.min().item<float>(), 0.0f);
  EXPECT_LE(maps.quality.max().item<float>(), 1.0f);
}

TEST(GraspNetworkTest, BaselinesMatchTheirPublishedParameterCounts) {
  ArchSpec gg;
  gg.arch = "ggcnn";
  gg.input = "depth";
  const int64_t gg_params = CountParameters(*BuildNetwork(gg));
  EXPECT_NEAR(gg_params, 62420, 0.02 * 62420) << gg_params;
  ArchSpec gr;
  gr.arch = "grconvnet";
  const int64_t gr_params = CountParameters(*BuildNetwork(gr));
  EXPECT_NEAR(gr_params, 1900900, 0.02 * 1900900) << gr_params;
  torch::NoGradGuard no_grad;
  for (const auto& spec : {gg, gr}) {
    auto net = BuildNetwork(spec);
    net->eval();
    const auto maps = net->forward(torch::rand({1, spec.input_channels(), 224, 224}));
    EXPECT_EQ(maps.width.sizes().vec(), (std::vector<int64_t>{1, 1, 224, 224})) << spec.arch;
  }
}

TEST(GraspNetworkTest, FlopsMatchAHandCountOfGgCnn) {
  // Convolutions only (2 x MACs): 9x9/3 to 74^2, 5x5/2 to 37^2, 3x3/2 to 19^2, the up-sampling
  // convs at 37^2, 74^2, 224^2 (3x3 8>8, 5x5 8>16, 9x9 16>32), four 2x2 heads at 224^2.
  auto conv = [](double out_side, double in_c, double out_c, double k) {
    return 2.0 * out_side * out_side * in_c * out_c * k * k;
  };
  const double expected = conv(74, 1, 32, 9) + conv(37, 32, 16, 5) + conv(19, 16, 8, 3) +
                          conv(37, 8, 8, 3) + conv(74, 8, 16, 5) + conv(224, 16, 32, 9) +
                          4 * conv(224, 32, 1, 2);
  ArchSpec gg;
  gg.arch = "ggcnn";
  gg.input = "depth";
  auto net = BuildNetwork(gg);
  EXPECT_NEAR(CountFlops(*net), expected, 0.01 * expected);
  auto model_two = BuildNetwork(ArchSpec{});
  RecordProperty("model_two_gflops", std::to_string(CountFlops(*model_two) / 1e9));
  EXPECT_LT(CountFlops(*model_two), CountFlops(*BuildNetwork([] {
    ArchSpec gr;
    gr.arch = "grconvnet";
    return gr;
  }())));
}

// The channels-last layout with fused heads is a speed-up only: the same maps as the plain layout
// in evaluation mode (float, as inference runs), and the same gradients in training mode (in
// double, where float's rounding over batch norm's sums, about 1e-3 of the largest gradient,
// cannot hide a real difference), for the two networks that use it.
TEST(GraspNetworkTest, ChannelsLastGivesThePlainLayoutsMapsAndGradients) {
  for (const char* arch : {"ggcnn", "grconvnet"}) {
    ArchSpec spec;
    spec.arch = arch;
    spec.input_size = 64;
    torch::manual_seed(3);
    auto net = BuildNetwork(spec);
    const torch::Tensor x = torch::rand({2, 4, 64, 64});
    std::vector<GraspMaps> maps;
    net->eval();
    for (bool channels_last : {false, true}) {
      net->channels_last = channels_last;
      torch::NoGradGuard no_grad;
      maps.push_back(net->forward(x));
    }
    EXPECT_TRUE(torch::allclose(maps[0].quality, maps[1].quality, 1e-5, 1e-6)) << arch;
    EXPECT_TRUE(torch::allclose(maps[0].cos2, maps[1].cos2, 1e-5, 1e-6)) << arch;
    EXPECT_TRUE(torch::allclose(maps[0].sin2, maps[1].sin2, 1e-5, 1e-6)) << arch;
    EXPECT_TRUE(torch::allclose(maps[0].width, maps[1].width, 1e-5, 1e-6)) << arch;
    EXPECT_EQ(maps[1].quality.sizes(), (std::vector<int64_t>{2, 1, 64, 64})) << arch;

    net->to(torch::kFloat64);
    net->train();
    std::vector<std::vector<torch::Tensor>> grads(2);
    for (bool channels_last : {false, true}) {
      net->channels_last = channels_last;
      net->zero_grad();
      const GraspMaps m = net->forward(x.to(torch::kFloat64));
      (m.quality.sum() + m.cos2.square().sum() + m.sin2.sum() + m.width.abs().sum()).backward();
      for (const auto& p : net->parameters()) grads[channels_last].push_back(p.grad().clone());
    }
    ASSERT_EQ(grads[0].size(), grads[1].size());
    for (std::size_t i = 0; i < grads[0].size(); ++i) {
      EXPECT_TRUE(torch::allclose(grads[0][i], grads[1][i], 1e-9, 1e-9)) << arch << " parameter " << i;
    }
  }
}

TEST(GraspNetworkTest, InputModesAndRscVariantsBuild) {
  for (const char* input : {"rgbd", "depth", "rgb"}) {
    ArchSpec spec;
    spec.input = input;
    spec.rsc = RscVariant::kNone;
    auto net = BuildNetwork(spec);
    torch::NoGradGuard no_grad;
    net->eval();
    EXPECT_EQ(net->forward(torch::rand({1, spec.input_channels(), 64, 64})).quality.size(2), 64);
  }
}

TEST(GraspNetworkTest, BadGenomesNameThePosition) {
  EXPECT_THAT(ErrorOf([] { ParseGenome("B,H,SE,L"); }), HasSubstr("must have 8 cells"));
  EXPECT_THAT(ErrorOf([] { ParseGenome("B,H,XX,L,A,H,SE,K"); }),
              HasSubstr("genome position 3 is 'XX', expected an attention cell"));
  EXPECT_THAT(ErrorOf([] { ParseGenome("B,H,SE,A,A,H,SE,K"); }),
              HasSubstr("genome position 4 is 'A', expected a reduction cell (I-P)"));
}

TEST(GraspNetworkTest, WrongInputChannelsGiveAClearError) {
  auto net = BuildNetwork(ArchSpec{});
  net->eval();
  torch::NoGradGuard no_grad;
  const std::string message = ErrorOf([&] { net->Predict(torch::rand({1, 3, 64, 64})); });
  EXPECT_THAT(message, HasSubstr("expects [N,4,H,W] (rgbd input"));
  EXPECT_THAT(message, HasSubstr("got [1, 3, 64, 64]"));
}

TEST(ModelFileTest, SaveThenLoadGivesBitIdenticalOutputs) {
  const auto path = (std::filesystem::temp_directory_path() / "nasgrasp_model_test.pt").string();
  torch::manual_seed(1);
  auto net = BuildNetwork(ArchSpec{});
  net->eval();
  SaveModel(path, *net);
  auto loaded = LoadModel(path);
  EXPECT_EQ(loaded->spec.Serialize(), net->spec.Serialize());
  torch::NoGradGuard no_grad;
  const auto x = torch::rand({1, 4, 112, 112});
  const auto a = net->forward(x), b = loaded->forward(x);
  EXPECT_TRUE(torch::equal(a.quality, b.quality));
  EXPECT_TRUE(torch::equal(a.width, b.width));
}

TEST(ModelFileTest, TheInputSizeTravelsWithTheModel) {
  ArchSpec small;
  small.input_size = 112;
  EXPECT_EQ(small.Serialize(), "arch=B,H,SE,L,A,H,SE,K;input=rgbd;rsc=full;channels=32;size=112");
  EXPECT_EQ(ArchSpec::Parse(small.Serialize()).input_size, 112);
  EXPECT_EQ(ArchSpec{}.Serialize().find("size="), std::string::npos);  // older files read as before
  EXPECT_THAT(ErrorOf([] { ArchSpec::Parse("arch=ggcnn;input=depth;size=100"); }),
              HasSubstr("input size must be a multiple of 8"));
  const auto path = (std::filesystem::temp_directory_path() / "nasgrasp_model_size_test.pt").string();
  SaveModel(path, *BuildNetwork(small));
  EXPECT_EQ(LoadModel(path)->spec.input_size, 112);
  const torch::Tensor input = PrepareInput(cv::Mat(300, 300, CV_8UC3, cv::Scalar(9, 9, 9)),
                                           cv::Mat(300, 300, CV_32FC1, cv::Scalar(0.7f)), small, CropBox{10, 10, 224});
  EXPECT_EQ(input.sizes(), (std::vector<int64_t>{1, 4, 112, 112}));
  std::filesystem::remove(path);
}

TEST(ModelFileTest, WrongArchitectureTruncatedAndForeignFilesAreRejected) {
  const auto dir = std::filesystem::temp_directory_path() / "nasgrasp_model_errors";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "m.pt").string();
  ArchSpec gg;
  gg.arch = "ggcnn";
  gg.input = "depth";
  SaveModel(path, *BuildNetwork(gg));
  EXPECT_THAT(ErrorOf([&] { LoadModel(path, ArchSpec{}); }), HasSubstr("holds architecture 'arch=ggcnn"));
  // Truncate the file to half.
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  EXPECT_THAT(ErrorOf([&] { LoadModel(path); }), HasSubstr("truncated or corrupt"));
  const std::string text = (dir / "text.pt").string();
  std::ofstream(text) << "not a model";
  EXPECT_THAT(ErrorOf([&] { LoadModel(text); }), HasSubstr(text));
  EXPECT_THAT(ErrorOf([&] { LoadModel((dir / "missing.pt").string()); }), HasSubstr("not found"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nasgrasp

#include "model/cam.h"

namespace nasgrasp {
namespace {

TEST(CamTest, GradCamIsANormalisedMapAtTheInputSizeForEveryLayer) {
  torch::manual_seed(2);
  auto net = BuildNetwork(ArchSpec{});
  const auto input = torch::rand({1, 4, 96, 96});
  const auto layers = CamLayers(*net);
  ASSERT_EQ(layers.size(), 11u);  // 8 cells + 3 RSC blocks
  EXPECT_EQ(layers.front(), "cell0_B");
  EXPECT_EQ(layers.back(), "rsc2");
  for (const auto& layer : {layers[1], layers[6], layers.back()}) {
    const FloatImage cam = GradCam(*net, input, layer);
    ASSERT_EQ(cam.width, 96);
    ASSERT_EQ(cam.height, 96);
    const auto [lo, hi] = std::minmax_element(cam.data.begin(), cam.data.end());
    EXPECT_GE(*lo, 0.0f) << layer;
    EXPECT_LE(*hi, 1.0f + 1e-6f) << layer;
  }
  EXPECT_THROW(GradCam(*net, input, "cell9_Z"), std::invalid_argument);
  ArchSpec gg;
  gg.arch = "ggcnn";
  gg.input = "depth";
  EXPECT_THROW(GradCam(*BuildNetwork(gg), torch::rand({1, 1, 64, 64}), "x"), std::invalid_argument);
}

TEST(CamTest, ObjectFractionIsTheShareOfActivationInsideTheMask) {
  FloatImage cam{4, 1, {1.0f, 1.0f, 2.0f, 0.0f}};
  EXPECT_DOUBLE_EQ(CamObjectFraction(cam, {false, false, true, true}), 0.5);
  EXPECT_DOUBLE_EQ(CamObjectFraction(cam, {true, true, true, true}), 1.0);
  EXPECT_THROW(CamObjectFraction(cam, {true}), std::invalid_argument);
}

}  // namespace
}  // namespace nasgrasp
