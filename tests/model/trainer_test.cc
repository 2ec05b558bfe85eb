// Training smoke runs on a tiny synthetic dataset in Jacquard's format: the run folder holds what
// it should, the loss is finite and falls where the set can be overfit, and a run stopped after one epoch and resumed ends with exactly
// the weights of an uninterrupted run.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "model/grasp_dataset.h"
#include "model/model_file.h"
#include "model/trainer.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;

// Six scenes of a dark bar on a grey table, grasped across its middle.
fs::path MakeTinyDataset(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  for (int i = 0; i < 6; ++i) {
    const std::string object = "bar" + std::to_string(i % 3);
    fs::create_directories(dir / object);
    const std::string stem = std::to_string(i) + "_" + object;
    cv::Mat rgb(240, 240, CV_8UC3, cv::Scalar(150, 150, 150));
    cv::Mat depth(240, 240, CV_32FC1, cv::Scalar(0.70f));
    const double angle = 0.3 * i;
    const GraspRectangle bar{120, 120, angle + M_PI / 2, 80, 20};  // the bar's long axis
    std::vector<cv::Point> poly;
    for (const auto& p : bar.Corners()) poly.emplace_back(static_cast<int>(p.u), static_cast<int>(p.v));
    cv::fillConvexPoly(rgb, poly, cv::Scalar(40, 40, 200));
    cv::fillConvexPoly(depth, poly, cv::Scalar(0.67f));
    cv::imwrite((dir / object / (stem + "_RGB.png")).string(), rgb);
    cv::imwrite((dir / object / (stem + "_perfect_depth.tiff")).string(), depth);
    WriteJacquardGrasps((dir / object / (stem + "_grasps.txt")).string(), {{120, 120, angle, 40, 12}});
  }
  return dir;
}

TrainConfig TinyConfig(const fs::path& data, const fs::path& out) {
  TrainConfig c;
  c.arch.arch = "ggcnn";
  c.arch.input = "depth";
  c.data = {"jacquard:" + data.string()};
  c.split = {"image", 3, 0, 0};
  c.epochs = 2;
  c.batch = 2;
  c.seed = 5;
  c.out_dir = out.string();
  c.progress = false;
  c.example.crop_size = 200;
  return c;
}

torch::Tensor FlatWeights(GraspNetworkImpl& net) {
  std::vector<torch::Tensor> parts;
  for (const auto& p : net.parameters()) parts.push_back(p.detach().flatten());
  return torch::cat(parts);
}

TEST(TrainerTest, SmokeRunWritesTheRunFolder) {
  const fs::path data = MakeTinyDataset("nasgrasp_tiny_ds");
  const fs::path out = fs::temp_directory_path() / "nasgrasp_train_smoke";
  fs::remove_all(out);
  const TrainResult r = Train(TinyConfig(data, out));
  EXPECT_EQ(r.train_samples, 4);
  EXPECT_EQ(r.val_samples, 2);
  ASSERT_EQ(r.history.size(), 2u);
  for (const auto& h : r.history) EXPECT_TRUE(std::isfinite(h.loss) && h.loss > 0);
  for (const char* file : {"config.json", "log.csv", "loss.png", "model.pt", "checkpoint.pt", "state.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_NO_THROW(LoadModel((out / "model.pt").string()));
}

// Training learns: on four images it can overfit, the loss falls to under half its first epoch's.
TEST(TrainerTest, TheLossFallsOnASetItCanOverfit) {
  const fs::path data = MakeTinyDataset("nasgrasp_tiny_ds3");
  const fs::path out = fs::temp_directory_path() / "nasgrasp_train_overfit";
  fs::remove_all(out);
  TrainConfig config = TinyConfig(data, out);
  config.epochs = 8;  // measured: 0.121 -> 0.015 (8x) by epoch 8
  const TrainResult r = Train(config);
  ASSERT_EQ(r.history.size(), 8u);
  EXPECT_LT(r.history.back().loss, 0.5 * r.history.front().loss)
      << "first " << r.history.front().loss << ", last " << r.history.back().loss;
}

TEST(TrainerTest, ResumedRunEndsWithTheSameWeights) {
  const fs::path data = MakeTinyDataset("nasgrasp_tiny_ds2");
  const fs::path whole = fs::temp_directory_path() / "nasgrasp_train_whole";
  const fs::path parts = fs::temp_directory_path() / "nasgrasp_train_parts";
  fs::remove_all(whole);
  fs::remove_all(parts);
  TrainConfig config = TinyConfig(data, whole);
  config.milestones = {1};  // lr drops after the first epoch: the resumed run must follow
  Train(config);
  config.out_dir = parts.string();
  config.max_steps = 2;  // killed after its first epoch (two steps)
  Train(config);
  config.max_steps = 0;
  config.resume = true;
  Train(config);
  torch::serialize::InputArchive a, b;
  auto net_a = BuildNetwork(config.arch), net_b = BuildNetwork(config.arch);
  a.load_from((whole / "checkpoint.pt").string());
  b.load_from((parts / "checkpoint.pt").string());
  net_a->load(a);
  net_b->load(b);
  EXPECT_TRUE(torch::equal(FlatWeights(*net_a), FlatWeights(*net_b)));
}

}  // namespace
}  // namespace nasgrasp
