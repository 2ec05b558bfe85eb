// `train`'s and `eval`'s options, each through the command line and each checked on what it
// changes: the learning rate and its schedule, a starting model, the split seed, the fraction, the
// step limit, the quality labels, the crop and network sizes, the validation crop, the input and
// RSC variant; eval's --against test, --per-sample rows and --crop-size.
//
// Most checks train from the shipped GG-CNN (results/models/ggcnn.pt) with a learning rate so
// small (1e-30) that no weight moves: the trainer's validation must then equal `eval` of the
// shipped model on the same fold, crop and size, sample by sample.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/support/test_support.h"

namespace nasgrasp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using nasgrasp::testing::CommandOutput;
using nasgrasp::testing::GenerateTinyDataset;
using nasgrasp::testing::JsonIn;
using nasgrasp::testing::RunNasgrasp;

const std::string kShippedGgcnn = std::string(NASGRASP_SOURCE_ROOT) + "/results/models/ggcnn.pt";

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// One column of a run's log.csv (header epoch,loss,lr,...), as text.
std::vector<std::string> LogColumn(const fs::path& run, const std::string& name) {
  std::ifstream in(run / "log.csv");
  std::string line, cell;
  std::getline(in, line);
  std::stringstream header(line);
  int column = 0, wanted = -1;
  while (std::getline(header, cell, ',')) {
    if (cell == name) wanted = column;
    ++column;
  }
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int c = 0; std::getline(row, cell, ','); ++c) {
      if (c == wanted) values.push_back(cell);
    }
  }
  return values;
}

// eval's --per-sample rows (model,id,correct,iou,u,v,angle,opening) of one model, without the
// model column: id -> the rest.
std::map<std::string, std::string> PerSampleRows(const fs::path& csv, const std::string& model) {
  std::map<std::string, std::string> rows;
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (line.substr(0, comma) != model) continue;
    const std::string rest = line.substr(comma + 1);
    rows[rest.substr(0, rest.find(','))] = rest;
  }
  return rows;
}

class TrainOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = nasgrasp::testing::FreshTestFolder("nasgrasp_train_options_");
    const std::string failure = GenerateTinyDataset(Dir("ds"));
    ASSERT_EQ(failure, "") << failure;
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const std::string& name) const { return (root_ / name).string(); }
  // `train` of GG-CNN on the tiny set (folds of 3, fold 0 validates), one thread, with `flags`.
  CommandOutput Train(const std::string& out, const std::string& flags) const {
    return RunNasgrasp("--quiet train --arch ggcnn --data sim:" + Dir("ds") + " --batch 2 --split image:3:0 --threads 1 " +
                       flags + " --out " + Dir(out));
  }
  // From the shipped GG-CNN with weights that cannot move.
  CommandOutput TrainFrozen(const std::string& out, const std::string& flags) const {
    return Train(out, "--depth-scaling support --init " + kShippedGgcnn + " --lr 1e-30 --epochs 1 " + flags);
  }
  fs::path root_;
};

// --init and --lr: a vanishing rate keeps the starting model's every grasp, a real one moves them.
// --split-seed: each seed validates on its own fold, and the trainer's figure is eval's on it.
TEST_F(TrainOptionsTest, InitLrAndSplitSeed) {
  std::set<std::string> folds[2];
  for (int seed : {0, 1}) {
    const std::string run = "frozen" + std::to_string(seed);
    const auto train = TrainFrozen(run, "--split-seed " + std::to_string(seed));
    ASSERT_EQ(train.exit_code, 0) << train.text;
    const auto config = ReadJson(Dir(run) + "/config.json");
    EXPECT_EQ(config["split"]["seed"], seed);
    EXPECT_EQ(config["init_model"], kShippedGgcnn);
    EXPECT_DOUBLE_EQ(config["lr"].get<double>(), 1e-30);
    const std::string csv = Dir(run + ".csv"), model = Dir(run) + "/model.pt";
    const auto eval = RunNasgrasp("eval --model " + model + "," + kShippedGgcnn + " --data sim:" + Dir("ds") +
                                  " --split image:3:0 --seed " + std::to_string(seed) + " --per-sample " + csv + " --json");
    ASSERT_EQ(eval.exit_code, 0) << eval.text;
    const auto trained_rows = PerSampleRows(csv, model);
    EXPECT_EQ(trained_rows, PerSampleRows(csv, kShippedGgcnn));
    for (const auto& [id, row] : trained_rows) folds[seed].insert(id);
    const auto state = ReadJson(Dir(run) + "/state.json");
    EXPECT_DOUBLE_EQ(state["best_accuracy"].get<double>(), JsonIn(eval.text)["models"][0]["accuracy"].get<double>());
    EXPECT_NEAR(state["history"][0]["val_iou"].get<double>(), JsonIn(eval.text)["models"][0]["mean_iou"].get<double>(),
                1e-9);
  }
  EXPECT_EQ(folds[0].size(), 2u);
  EXPECT_EQ(folds[1].size(), 2u);
  EXPECT_NE(folds[0], folds[1]);

  const auto moved = Train("moved", "--depth-scaling support --init " + kShippedGgcnn + " --lr 1e-2 --epochs 1");
  ASSERT_EQ(moved.exit_code, 0) << moved.text;
  const std::string csv = Dir("moved.csv");
  ASSERT_EQ(RunNasgrasp("eval --model " + Dir("moved") + "/model.pt," + kShippedGgcnn + " --data sim:" + Dir("ds") +
                        " --per-sample " + csv).exit_code, 0);
  EXPECT_NE(PerSampleRows(csv, Dir("moved") + "/model.pt"), PerSampleRows(csv, kShippedGgcnn));

  // The shipped model scales depth from the support: without that flag it is another network.
  const auto refused = Train("refused", "--init " + kShippedGgcnn + " --epochs 1");
  EXPECT_EQ(refused.exit_code, 2) << refused.text;
  EXPECT_THAT(refused.text, HasSubstr(kShippedGgcnn));
  EXPECT_THAT(refused.text, HasSubstr("depth=support"));
}

// --milestones and --gamma set each epoch's rate; --fraction the training images; --max-steps
// stops inside the first epoch, whose loss is then the first batch's alone.
TEST_F(TrainOptionsTest, ScheduleFractionAndStepLimit) {
  ASSERT_EQ(Train("schedule", "--epochs 3 --lr 0.002 --milestones 1,2 --gamma 0.5").exit_code, 0);
  EXPECT_EQ(LogColumn(Dir("schedule"), "lr"), (std::vector<std::string>{"0.002", "0.001", "0.0005"}));
  EXPECT_EQ(ReadJson(Dir("schedule") + "/config.json")["milestones"], nlohmann::json::array({1, 2}));

  const auto whole = Train("whole", "--epochs 1");
  const auto half = Train("half", "--epochs 1 --fraction 0.5");
  ASSERT_EQ(whole.exit_code, 0) << whole.text;
  ASSERT_EQ(half.exit_code, 0) << half.text;
  EXPECT_THAT(whole.text, HasSubstr(" on 4 samples;"));  // 6 scenes, a third validates
  EXPECT_THAT(half.text, HasSubstr(" on 2 samples;"));
  EXPECT_DOUBLE_EQ(ReadJson(Dir("half") + "/config.json")["train_fraction"].get<double>(), 0.5);

  ASSERT_EQ(Train("one_step", "--epochs 3 --max-steps 1").exit_code, 0);
  const auto losses = LogColumn(Dir("one_step"), "loss");
  ASSERT_EQ(losses.size(), 1u);  // stopped in epoch 1 of 3
  EXPECT_NE(losses[0], LogColumn(Dir("whole"), "loss")[0]);  // one batch of the two
  ASSERT_EQ(Train("one_step_again", "--epochs 3 --max-steps 1").exit_code, 0);
  EXPECT_EQ(LogColumn(Dir("one_step_again"), "loss"), losses);  // the difference is the limit, not chance
}

// --labels: the success-rate target gives another loss on the same batches (the positives'
// loss repeats exactly).
TEST_F(TrainOptionsTest, LabelsChangeTheTarget) {
  for (const char* run : {"positives", "positives_again"}) ASSERT_EQ(Train(run, "--epochs 1").exit_code, 0);
  ASSERT_EQ(Train("rate", "--epochs 1 --labels success-rate").exit_code, 0);
  EXPECT_EQ(ReadJson(Dir("rate") + "/config.json")["labels"], "success-rate");
  EXPECT_EQ(LogColumn(Dir("positives"), "loss"), LogColumn(Dir("positives_again"), "loss"));
  EXPECT_NE(LogColumn(Dir("positives"), "loss"), LogColumn(Dir("rate"), "loss"));
  EXPECT_NE(Train("bad", "--epochs 1 --labels maybe").exit_code, 0);
}

// --crop-size: the trainer validates at that crop, as eval's --crop-size does; --network-size
// is kept in the model file, which then is another network than a 224 px one.
// --eval-crop gt is eval's --crop gt.
TEST_F(TrainOptionsTest, CropNetworkSizeAndEvalCrop) {
  ASSERT_EQ(TrainFrozen("crop160", "--crop-size 160").exit_code, 0);
  auto eval_iou = [&](const std::string& flags) {
    const auto out = RunNasgrasp("eval --json --model " + kShippedGgcnn + " --data sim:" + Dir("ds") +
                                 " --split image:3:0 " + flags);
    EXPECT_EQ(out.exit_code, 0) << out.text;
    return JsonIn(out.text)["models"][0]["mean_iou"].get<double>();
  };
  const double iou_160 = eval_iou("--crop-size 160");
  EXPECT_NEAR(ReadJson(Dir("crop160") + "/state.json")["history"][0]["val_iou"].get<double>(), iou_160, 1e-9);
  EXPECT_NE(iou_160, eval_iou(""));

  ASSERT_EQ(Train("small", "--epochs 1 --max-steps 1 --network-size 112").exit_code, 0);
  const auto info = RunNasgrasp("model info --json --model " + Dir("small") + "/model.pt");
  ASSERT_EQ(info.exit_code, 0) << info.text;
  EXPECT_EQ(JsonIn(info.text)["input_size"], 112);
  EXPECT_EQ(JsonIn(info.text)["flops_input"], "1x1x112x112");
  const auto refused = TrainFrozen("refused", "--network-size 112");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.text, HasSubstr("size=112")) << refused.text;

  ASSERT_EQ(TrainFrozen("gt", "--eval-crop gt").exit_code, 0);
  EXPECT_EQ(ReadJson(Dir("gt") + "/config.json")["eval_crop"], "gt");
  const double iou_gt = eval_iou("--crop gt");
  EXPECT_NEAR(ReadJson(Dir("gt") + "/state.json")["history"][0]["val_iou"].get<double>(), iou_gt, 1e-9);
  EXPECT_NE(iou_gt, eval_iou(""));
}

// train --input and --rsc reach the model file: model info of it matches model info of the
// architecture with the same flags.
TEST_F(TrainOptionsTest, InputAndRscReachTheModelFile) {
  const auto train = RunNasgrasp("--quiet train --arch B,H,SE,L,A,H,SE,K --input rgb --rsc conv --data sim:" + Dir("ds") +
                                 " --batch 2 --split image:3:0 --threads 1 --epochs 1 --max-steps 1 --out " + Dir("rgb"));
  ASSERT_EQ(train.exit_code, 0) << train.text;
  const auto from_file = RunNasgrasp("model info --json --model " + Dir("rgb") + "/model.pt");
  const auto from_flags = RunNasgrasp("model info --json --arch B,H,SE,L,A,H,SE,K --input rgb --rsc conv");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.text;
  const auto file = JsonIn(from_file.text), flags = JsonIn(from_flags.text);
  EXPECT_EQ(file["input"], "rgb");
  EXPECT_EQ(file["rsc"], "conv");
  EXPECT_EQ(file["params"], flags["params"]);
  EXPECT_EQ(file["layers"], flags["layers"]);
}

// --against: the paired t-test over positions, recomputed here from the accuracies it printed
// (dof 2 has the closed form p = 1 - t / sqrt(t^2 + 2)); --per-sample: one row a sample and model,
// appended, whose correct column adds up to each model's count.
TEST_F(TrainOptionsTest, EvalAgainstAndPerSample) {
  const std::string models = std::string(NASGRASP_SOURCE_ROOT) + "/results/models/";
  const char* archs[] = {"ggcnn --input depth", "grconvnet", "B,H,SE,L,A,H,SE,K"};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(RunNasgrasp("model init --seed 1 --arch " + std::string(archs[i]) + " --out " + Dir("fresh" + std::to_string(i) + ".pt"))
                  .exit_code, 0);
  }
  const std::string trained = models + "ggcnn.pt," + models + "grconvnet.pt," + models + "model_ii.pt";
  const std::string fresh = Dir("fresh0.pt") + "," + Dir("fresh1.pt") + "," + Dir("fresh2.pt");
  const std::string csv = Dir("rows.csv");
  const auto out = RunNasgrasp("eval --json --model " + trained + " --against " + fresh + " --data sim:" + Dir("ds") +
                               " --per-sample " + csv);
  ASSERT_EQ(out.exit_code, 0) << out.text;
  const auto j = JsonIn(out.text);
  ASSERT_EQ(j["models"].size(), 3u);
  ASSERT_EQ(j["against"].size(), 3u);
  std::vector<double> d;
  for (int i = 0; i < 3; ++i) {
    d.push_back(j["models"][i]["accuracy"].get<double>() - j["against"][i]["accuracy"].get<double>());
  }
  const double mean = (d[0] + d[1] + d[2]) / 3;
  double ss = 0;
  for (double x : d) ss += (x - mean) * (x - mean);
  ASSERT_GT(ss, 0) << "the differences must vary for a t statistic";
  const double t = mean / std::sqrt(ss / 2 / 3);
  EXPECT_NEAR(j["paired_t"]["t"].get<double>(), t, 1e-9);
  EXPECT_EQ(j["paired_t"]["dof"], 2);
  EXPECT_NEAR(j["paired_t"]["p"].get<double>(), 1 - std::abs(t) / std::sqrt(t * t + 2), 1e-6);

  std::ifstream in(csv);
  std::map<std::string, int> rows, correct;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::string model, id, ok;
    std::getline(row, model, ',');
    std::getline(row, id, ',');
    std::getline(row, ok, ',');
    ++rows[model];
    correct[model] += std::stoi(ok);
  }
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& side : {j["models"], j["against"]}) {
    for (const auto& m : side) {
      EXPECT_EQ(rows[m["model"]], 6);
      EXPECT_EQ(correct[m["model"]], m["correct"].get<int>());
    }
  }
  const std::string ggcnn = models + "ggcnn.pt";
  ASSERT_EQ(RunNasgrasp("eval --model " + ggcnn + " --data sim:" + Dir("ds") + " --per-sample " + csv).exit_code, 0);
  std::ifstream again(csv);
  int ggcnn_rows = 0;
  for (std::string line; std::getline(again, line);) ggcnn_rows += line.rfind(ggcnn + ",", 0) == 0;
  EXPECT_EQ(ggcnn_rows, 12);  // appended to the first run's six

  // Unequal sides have no pairing.
  const auto unpaired = RunNasgrasp("eval --json --model " + trained + " --against " + Dir("fresh0.pt") + " --data sim:" +
                                    Dir("ds"));
  ASSERT_EQ(unpaired.exit_code, 0) << unpaired.text;
  EXPECT_FALSE(JsonIn(unpaired.text).contains("paired_t"));
}

}  // namespace
}  // namespace nasgrasp
