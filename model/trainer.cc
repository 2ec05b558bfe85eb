#include "model/trainer.h"

#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <stdexcept>

#include "model/line_plot.h"
#include "model/memory_release.h"
#include "model/model_file.h"
#include "common/atomic_file.h"
#include "common/progress_line.h"
#include "common/seeding.h"
#include "common/text_format.h"
#include "common/worker_processes.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// Salts of the trainer's random streams (common/seeding.h).
constexpr std::uint64_t kSubsetSalt = 1, kShuffleSalt = 2, kAugmentSalt = 3;
// Steps between hand-backs of the allocator's freed pages (model/memory_release.h): a model II
// step at 224 px keeps ~0.24 GB, so 16 steps bound the growth to ~4 GB.
constexpr int kReleaseEverySteps = 16;

// Keeps only a square around the ground-truth centre, large enough for every augmented view.
GraspSample PreCrop(const GraspSample& s, int side) {
  const Point2 c = GroundTruthCentre(s);
  const cv::Mat& any = s.rgb.empty() ? s.depth : s.rgb;
  side = std::min({side, any.cols, any.rows});
  const CropBox box = CropAround(any.cols, any.rows, c.u, c.v, side);
  const cv::Rect r(box.u0, box.v0, side, side);
  GraspSample out;
  out.ref = s.ref;
  if (!s.rgb.empty()) out.rgb = s.rgb(r).clone();
  if (!s.depth.empty()) out.depth = s.depth(r).clone();
  out.positives = s.positives;
  out.failures = s.failures;
  for (auto* rects : {&out.positives, &out.failures}) {
    for (auto& p : *rects) {
      p.u -= box.u0;
      p.v -= box.v0;
    }
  }
  return out;
}

nlohmann::json ConfigJson(const TrainConfig& c) {
  nlohmann::json j{{"arch", c.arch.Serialize()},
          {"data", c.data},
          {"split", {{"mode", c.split.mode}, {"folds", c.split.folds}, {"fold", c.split.fold}, {"seed", c.split.seed}}},
          {"train_fraction", c.train_fraction},
          {"epochs", c.epochs},
          {"batch", c.batch},
          {"lr", c.lr},
          {"milestones", c.milestones},
          {"gamma", c.gamma},
          {"seed", c.seed},
          {"crop_size", c.example.crop_size},
          {"network_size", c.arch.input_size},
          {"labels", QualityLabelName(c.example.labels)},
          {"augment", {{"rotation_rad", c.example.augment.max_rotation_rad},
                       {"zoom", {c.example.augment.min_zoom, c.example.augment.max_zoom}},
                       {"shift_fraction", c.example.augment.max_shift_fraction}}},
          {"eval_crop", c.eval.crop},
          {"val_limit", c.val_limit},
          {"init_model", c.init_model}};
  // Absent when it follows `seed`: run folders made before the field existed still resume.
  if (c.subset_seed >= 0) j["subset_seed"] = c.subset_seed;
  return j;
}

void WriteLog(const fs::path& dir, const std::vector<EpochRecord>& history) {
  std::string csv = "epoch,loss,lr,val_accuracy,val_iou,seconds\n";
  PlotSeries loss{"train loss"}, acc{"val accuracy"};
  acc.rgb[0] = 214; acc.rgb[1] = 39; acc.rgb[2] = 40;
  for (const auto& h : history) {
    char line[160];
    std::snprintf(line, sizeof(line), "%d,%.6f,%.6g,%.4f,%.4f,%.1f\n", h.epoch, h.loss, h.lr, h.val_accuracy,
                  h.val_iou, h.seconds);
    csv += line;
    loss.x.push_back(h.epoch);
    loss.y.push_back(h.loss);
    acc.x.push_back(h.epoch);
    acc.y.push_back(h.val_accuracy);
  }
  WriteFileAtomically((dir / "log.csv").string(), csv);
  if (history.empty()) return;
  PlotConfig plot;
  plot.title = "training loss";
  plot.x_label = "epoch";
  plot.y_label = "Smooth L1 loss";
  plot.log_y = true;
  WritePlot((dir / "loss.png").string(), {loss}, plot);
  plot.title = "validation accuracy (rectangle metric)";
  plot.y_label = "accuracy";
  plot.log_y = false;
  WritePlot((dir / "val_accuracy.png").string(), {acc}, plot);
}

double LrAt(const TrainConfig& c, int epoch) {
  std::vector<int> milestones = c.milestones;
  if (milestones.empty()) milestones = {std::max(1, c.epochs / 2), std::max(1, c.epochs * 3 / 4)};
  double lr = c.lr;
  for (int m : milestones) {
    if (epoch > m) lr *= c.gamma;
  }
  return lr;
}

}  // namespace

std::vector<GraspSampleRef> IndexDatasets(const std::vector<std::string>& specs) {
  std::vector<GraspSampleRef> all;
  for (const auto& spec : specs) {
    auto refs = IndexDataset(spec);
    all.insert(all.end(), refs.begin(), refs.end());
  }
  return all;
}

std::vector<GraspSample> LoadSamples(const std::vector<GraspSampleRef>& refs, const std::vector<int>& indices) {
  std::vector<GraspSample> samples;
  samples.reserve(indices.size());
  for (int i : indices) samples.push_back(LoadSample(refs[i]));
  return samples;
}

namespace {

struct TrainingData {
  std::vector<GraspSample> train;  ///< pre-cropped, each with at least one positive grasp
  std::vector<GraspSample> val;
};

TrainingData LoadTrainingData(const TrainConfig& config) {
  const auto refs = IndexDatasets(config.data);
  const Split split = MakeSplit(refs, config.split);
  std::vector<int> train_indices = split.train;
  if (config.train_fraction < 1.0) {
    const std::uint64_t subset_seed = config.subset_seed >= 0 ? config.subset_seed : config.seed;
    std::mt19937_64 rng(ItemSeed(subset_seed, 0, kSubsetSalt));
    std::shuffle(train_indices.begin(), train_indices.end(), rng);
    train_indices.resize(std::max<std::size_t>(1, std::lround(train_indices.size() * config.train_fraction)));
    std::sort(train_indices.begin(), train_indices.end());
  }
  TrainingData data;
  const int keep = static_cast<int>(std::ceil(config.example.crop_size * 1.7));
  for (int i : train_indices) {
    GraspSample s = LoadSample(refs[i], config.example.labels == QualityLabel::kSuccessRate);
    if (s.positives.empty()) continue;  // nothing to learn from
    data.train.push_back(PreCrop(s, keep));
  }
  if (data.train.empty()) throw std::runtime_error("no training samples with positive grasps");
  std::vector<int> val_indices = split.test;
  if (config.val_limit > 0 && static_cast<int>(val_indices.size()) > config.val_limit) val_indices.resize(config.val_limit);
  data.val = LoadSamples(refs, val_indices);
  return data;
}

std::shared_ptr<GraspNetworkImpl> InitialNetwork(const TrainConfig& config) {
  torch::manual_seed(config.seed);
  auto network = BuildNetwork(config.arch);
  if (!config.init_model.empty()) {
    // Fine-tuning: the weights of a trained model of the same architecture.
    auto init = LoadModel(config.init_model, config.arch);
    torch::NoGradGuard no_grad;
    const auto from = init->named_parameters(), to = network->named_parameters();
    for (const auto& item : from) to[item.key()].copy_(item.value());
    const auto from_buffers = init->named_buffers(), to_buffers = network->named_buffers();
    for (const auto& item : from_buffers) to_buffers[item.key()].copy_(item.value());
  }
  return network;
}

// Where a run stands: the next epoch and the best so far (accuracy, then mean IoU on ties).
struct Progress {
  int start_epoch = 1;
  double best_accuracy = -1.0, best_iou = -1.0;
};

// Picks up a killed run from its folder (network, optimizer, history); a fresh start otherwise.
Progress ResumeFromFolder(const TrainConfig& config, const fs::path& dir, GraspNetworkImpl* network,
                          torch::optim::Adam* optimizer, TrainResult* result) {
  Progress progress;
  const fs::path state_path = dir / "state.json";
  if (config.resume && fs::exists(state_path)) {
    nlohmann::json state;
    std::ifstream(state_path) >> state;
    if (state.at("config") != ConfigJson(config)) {
      throw std::runtime_error(state_path.string() + ": the run folder was made with a different config; use a new --out");
    }
    torch::serialize::InputArchive model_archive;
    model_archive.load_from((dir / "checkpoint.pt").string());
    network->load(model_archive);
    torch::load(*optimizer, (dir / "optimizer.pt").string());
    for (const auto& h : state.at("history")) {
      result->history.push_back({h.at("epoch"), h.at("loss"), h.at("lr"), h.at("val_accuracy"), h.at("val_iou"),
                                 h.at("seconds")});
    }
    progress.start_epoch = state.at("epoch").get<int>() + 1;
    progress.best_accuracy = state.at("best_accuracy");
    result->best_epoch = state.at("best_epoch");
    for (const auto& h : result->history) {
      if (h.epoch == result->best_epoch) progress.best_iou = h.val_iou;
    }
  } else if (config.resume) {
    std::fprintf(stderr, "no checkpoint in %s: starting from scratch\n", dir.c_str());
  }
  WriteFileAtomically((dir / "config.json").string(), ConfigJson(config).dump(2) + "\n");
  return progress;
}

void SaveCheckpoint(const TrainConfig& config, const fs::path& dir, int epoch, const Progress& progress, bool best,
                    GraspNetworkImpl& network, torch::optim::Adam& optimizer, const TrainResult& result) {
  if (best) SaveModel((dir / "model.pt").string(), network);
  WriteAtomically((dir / "checkpoint.pt").string(), [&](const std::string& tmp) {
    torch::serialize::OutputArchive archive;
    network.save(archive);
    archive.save_to(tmp);
    return true;
  });
  WriteAtomically((dir / "optimizer.pt").string(), [&](const std::string& tmp) {
    torch::save(optimizer, tmp);
    return true;
  });
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : result.history) {
    history.push_back({{"epoch", h.epoch}, {"loss", h.loss}, {"lr", h.lr}, {"val_accuracy", h.val_accuracy},
                       {"val_iou", h.val_iou}, {"seconds", h.seconds}});
  }
  const nlohmann::json state{{"config", ConfigJson(config)}, {"epoch", epoch}, {"best_accuracy", progress.best_accuracy},
                             {"best_epoch", result.best_epoch}, {"history", history}};
  WriteFileAtomically((dir / "state.json").string(), state.dump(2) + "\n");
  WriteLog(dir, result.history);
}

// Steps of one epoch, shared with the progress line across epochs.
struct StepCounter {
  int total = 0, this_run = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// One epoch of optimisation; returns the mean loss of its batches.
double TrainEpoch(const TrainConfig& config, int epoch, const std::vector<GraspSample>& train, GraspNetworkImpl& network,
                  torch::optim::Adam& optimizer, StepCounter* steps) {
  ExampleConfig view = config.example;
  view.augment.enabled = true;
  const int steps_per_epoch = static_cast<int>((train.size() + config.batch - 1) / config.batch);
  network.train();
  std::vector<int> order(train.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 shuffle_rng(ItemSeed(config.seed, epoch, kShuffleSalt));
  std::shuffle(order.begin(), order.end(), shuffle_rng);
  double loss_sum = 0.0;
  int batches = 0;
  ProgressLine line(steps_per_epoch, config.progress);
  for (int b = 0; b < steps_per_epoch; ++b) {
    const std::vector<int> indices(order.begin() + b * config.batch,
                                   order.begin() + std::min<std::size_t>((b + 1) * config.batch, order.size()));
    const TrainingBatch batch =
        MakeTrainingBatch(train, indices, config.arch, view, ItemSeed(config.seed, epoch, kAugmentSalt));
    const double value = OptimiserStep(network, optimizer, batch.x, batch.y);
    loss_sum += value;
    ++batches;
    if (batches % kReleaseEverySteps == 0) ReleaseFreedMemory();
    ++steps->total;
    ++steps->this_run;
    if (config.progress) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - steps->start).count();
      const double rate = steps->this_run / std::max(1e-9, elapsed);
      const int left = (config.epochs - epoch) * steps_per_epoch + (steps_per_epoch - b - 1);
      line.Update(b + 1, "epoch " + std::to_string(epoch) + "/" + std::to_string(config.epochs) + "  step " +
                             std::to_string(b + 1) + "/" + std::to_string(steps_per_epoch) + "  loss " +
                             FormatFixed(loss_sum / batches, 4) + "  " + FormatFixed(rate, 2) + " steps/s  left " +
                             FormatDuration(left / std::max(rate, 1e-9)));
    }
    if (config.max_steps > 0 && steps->total >= config.max_steps) break;
  }
  line.Finish();
  return loss_sum / std::max(1, batches);
}

}  // namespace

torch::Tensor GraspLoss(const GraspMaps& maps, const torch::Tensor& y) {
  return torch::smooth_l1_loss(maps.quality, y.slice(1, 0, 1)) + torch::smooth_l1_loss(maps.cos2, y.slice(1, 1, 2)) +
         torch::smooth_l1_loss(maps.sin2, y.slice(1, 2, 3)) + torch::smooth_l1_loss(maps.width, y.slice(1, 3, 4));
}

double OptimiserStep(GraspNetworkImpl& network, torch::optim::Adam& optimizer, const torch::Tensor& x,
                     const torch::Tensor& y) {
  const torch::Tensor loss = GraspLoss(network.forward(x), y);
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
  const double value = loss.item<double>();
  if (!std::isfinite(value)) throw std::runtime_error("training diverged: loss is " + std::to_string(value));
  return value;
}

TrainResult Train(const TrainConfig& config) {
  config.arch.Validate();
  if (config.epochs < 1) throw std::invalid_argument("epochs must be >= 1 (got " + std::to_string(config.epochs) + ")");
  if (config.batch < 1) throw std::invalid_argument("batch must be >= 1 (got " + std::to_string(config.batch) + ")");
  if (!(config.lr > 0)) throw std::invalid_argument("lr must be > 0 (got " + std::to_string(config.lr) + ")");
  if (!(config.train_fraction > 0 && config.train_fraction <= 1)) {
    throw std::invalid_argument("train fraction must be in (0, 1]");
  }
  const TrainingData data = LoadTrainingData(config);
  TrainResult result;
  result.train_samples = static_cast<int>(data.train.size());
  result.val_samples = static_cast<int>(data.val.size());
  auto network = InitialNetwork(config);
  torch::optim::Adam optimizer(network->parameters(), torch::optim::AdamOptions(config.lr));
  const fs::path dir = config.out_dir;
  Progress progress;
  if (!dir.empty()) {
    fs::create_directories(dir);
    progress = ResumeFromFolder(config, dir, network.get(), &optimizer, &result);
  }
  // Validation sees what training sees: the same crop (and the network's input size).
  EvalConfig eval = config.eval;
  eval.crop_size = config.example.crop_size;
  StepCounter steps;
  for (int epoch = progress.start_epoch; epoch <= config.epochs; ++epoch) {
    EpochRecord record;
    record.epoch = epoch;
    record.lr = LrAt(config, epoch);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(record.lr);
    const auto t_epoch = std::chrono::steady_clock::now();
    record.loss = TrainEpoch(config, epoch, data.train, *network, optimizer, &steps);
    const EvalResult val = Evaluate(*network, data.val, eval);
    ReleaseFreedMemory();  // what validation kept (model/memory_release.h)
    record.val_accuracy = val.accuracy;
    record.val_iou = val.mean_iou;
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_epoch).count();
    result.history.push_back(record);
    const bool best = val.accuracy > progress.best_accuracy ||
                      (val.accuracy == progress.best_accuracy && val.mean_iou > progress.best_iou);
    if (best) {
      progress.best_accuracy = val.accuracy;
      progress.best_iou = val.mean_iou;
      result.best_epoch = epoch;
      result.best_val = val;
    }
    if (config.progress) {
      std::fprintf(stderr, "epoch %d/%d  loss %.4f  val accuracy %.3f (%d/%d)  %.0f s%s\n", epoch, config.epochs,
                   record.loss, val.accuracy, val.correct, val.n, record.seconds, best ? "  best" : "");
    }
    if (!dir.empty()) SaveCheckpoint(config, dir, epoch, progress, best, *network, optimizer, result);
    if (config.max_steps > 0 && steps.total >= config.max_steps) break;
  }
  if (!dir.empty()) {
    result.model_path = (dir / "model.pt").string();
    result.network = LoadModel(result.model_path);
    result.best_val = Evaluate(*result.network, data.val, eval);
  } else {
    result.network = network;
  }
  return result;
}

}  // namespace nasgrasp
