#pragma once
// Training a grasp network: Adam, Smooth L1 on the four maps, a multi-step learning-rate
// schedule, validation on a held-out split after every epoch, and a run folder that holds the
// resolved config, the log, a loss-curve PNG, a checkpoint per epoch (for --resume) and the best
// model by validation accuracy. Deterministic in the seed: a resumed run continues exactly.

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/dataset_split.h"
#include "model/evaluation.h"
#include "model/training_example.h"

namespace nasgrasp {

struct TrainConfig {
  ArchSpec arch;
  std::vector<std::string> data;  ///< dataset specs (cornell:DIR, jacquard:DIR, sim:DIR)
  SplitSpec split;                ///< its test fold is the validation set
  double train_fraction = 1.0;    ///< a random fraction of the training split (search proxy)
  /// The stream that draws that fraction; -1: `seed`'s. A proxy study sets one for every
  /// architecture, so that they all train on the same images.
  std::int64_t subset_seed = -1;
  int epochs = 10;
  int batch = 16;
  double lr = 1e-3;
  std::vector<int> milestones;    ///< epochs after which lr *= gamma; empty = 50 % and 75 %
  double gamma = 0.1;
  std::uint64_t seed = 0;
  std::string out_dir;            ///< empty: no run folder (search candidates)
  bool resume = false;
  int max_steps = 0;              ///< stop after this many optimiser steps (0 = all): smoke runs
  std::string init_model;         ///< start from this model file's weights (same architecture)
  int val_limit = 0;              ///< validate on the first this many of the split (0 = all)
  ExampleConfig example;          ///< augment.enabled is set for training views
  EvalConfig eval;
  bool progress = true;           ///< a progress line on stderr
};

struct EpochRecord {
  int epoch = 0;
  double loss = 0.0, lr = 0.0, val_accuracy = 0.0, val_iou = 0.0, seconds = 0.0;
};

struct TrainResult {
  std::vector<EpochRecord> history;
  EvalResult best_val;
  int best_epoch = 0;
  int train_samples = 0, val_samples = 0;
  std::string model_path;  ///< best model (empty without a run folder)
  /// With a run folder the best network (reloaded from model.pt), without one the last.
  std::shared_ptr<GraspNetworkImpl> network;
};

/// @throws std::runtime_error / std::invalid_argument for bad data, config or run folder.
TrainResult Train(const TrainConfig& config);

/// The training loss: Smooth L1 on each of the four maps against targets y [B,4,S,S] (quality,
/// cos, sin, width), summed.
torch::Tensor GraspLoss(const GraspMaps& maps, const torch::Tensor& y);

/// One step of the trainer's optimisation on a batch: inputs x [B,C,S,S], targets y [B,4,S,S]
/// (quality, cos, sin, width). Returns the loss. @throws std::runtime_error when it is not finite.
double OptimiserStep(GraspNetworkImpl& network, torch::optim::Adam& optimizer, const torch::Tensor& x,
                     const torch::Tensor& y);

/// Loads refs[i] for every i in `indices`, in order.
std::vector<GraspSample> LoadSamples(const std::vector<GraspSampleRef>& refs, const std::vector<int>& indices);

/// All refs of several dataset specs, in order.
std::vector<GraspSampleRef> IndexDatasets(const std::vector<std::string>& specs);

}  // namespace nasgrasp
