// `nasgrasp train`: trains a grasp network (model/trainer.h) into a run folder.

#include <torch/torch.h>

#include <iostream>

#include "app/arg_parsing.h"
#include "app/commands.h"
#include "model/rsc_block.h"
#include "model/trainer.h"

namespace nasgrasp::app {
namespace {

struct TrainFlags {
  std::string arch = kModelTwo, input, rsc = "full", split = "image:5:0", out, milestones, crop = "center", init,
              depth_scaling = "crop", labels = "positives";
  std::vector<std::string> data;
  int epochs = 10, batch = 16, max_steps = 0, crop_size = 224, network_size = 224, threads = 0;
  double lr = 1e-3, gamma = 0.1, fraction = 1.0;
  std::uint64_t seed = 0, split_seed = 0;
  bool resume = false;
};

void Run(const TrainFlags& f) {
  if (f.threads > 0) torch::set_num_threads(f.threads);
  TrainConfig config;
  config.arch.arch = f.arch;
  config.arch.input = f.input.empty() ? (f.arch == "ggcnn" ? "depth" : "rgbd") : f.input;
  config.arch.rsc = ParseRscVariant(f.rsc);
  config.arch.input_size = f.network_size;
  config.arch.depth_scaling = ParseDepthScaling(f.depth_scaling);
  config.data = f.data;
  config.split = SplitSpec::Parse(f.split);
  config.split.seed = f.split_seed;  // not the training seed: runs of several seeds share one split
  config.epochs = f.epochs;
  config.batch = f.batch;
  config.lr = f.lr;
  config.gamma = f.gamma;
  config.train_fraction = f.fraction;
  config.seed = f.seed;
  config.out_dir = f.out;
  config.resume = f.resume;
  config.max_steps = f.max_steps;
  config.example.crop_size = f.crop_size;
  config.example.labels = ParseQualityLabel(f.labels);
  config.eval.crop = f.crop;
  config.init_model = f.init;
  if (!f.milestones.empty()) {
    for (double m : ParseNumberList("--milestones", f.milestones, kAnyCount, "E1,E2,... (epochs)")) {
      config.milestones.push_back(static_cast<int>(m));
    }
  }
  const TrainResult r = Train(config);
  std::cout << "trained " << config.arch.Serialize() << " on " << r.train_samples << " samples; best epoch "
            << r.best_epoch << ": validation accuracy " << r.best_val.accuracy << " (" << r.best_val.correct << "/"
            << r.best_val.n << ", crop " << config.eval.crop << "), mean IoU " << r.best_val.mean_iou << "\n"
            << "model: " << r.model_path << "\n";
}

}  // namespace

void RegisterTrainCommand(CLI::App* app) {
  auto f = std::make_shared<TrainFlags>();
  auto* cmd = app->add_subcommand("train", "Train a grasp network into a run folder");
  cmd->add_option("--arch", f->arch, "A genome (8 cells), ggcnn or grconvnet")->capture_default_str();
  cmd->add_option("--input", f->input, "rgbd, depth or rgb (default: depth for ggcnn, else rgbd)");
  cmd->add_option("--rsc", f->rsc, "RSC blocks: full, conv, swin, none")->capture_default_str();
  cmd->add_option("--data", f->data, "Datasets: cornell:DIR, jacquard:DIR, sim:DIR (several allowed)")->required();
  cmd->add_option("--split", f->split, "MODE:FOLDS:FOLD, MODE image or object; the fold validates")
      ->capture_default_str();
  cmd->add_option("--epochs", f->epochs)->capture_default_str();
  cmd->add_option("--batch", f->batch)->capture_default_str();
  cmd->add_option("--lr", f->lr, "Adam learning rate")->capture_default_str();
  cmd->add_option("--milestones", f->milestones, "Epochs after which lr *= gamma (default 50%, 75%)");
  cmd->add_option("--gamma", f->gamma)->capture_default_str();
  cmd->add_option("--fraction", f->fraction, "Random fraction of the training split")->capture_default_str();
  cmd->add_option("--seed", f->seed, "Initial weights, data order, augmentation")->capture_default_str();
  cmd->add_option("--split-seed", f->split_seed, "Which images fall in which fold (as eval's --seed)")
      ->capture_default_str();
  cmd->add_option("--labels", f->labels,
                  "Quality target: positives (1 on each positive) or success-rate (the fraction of the "
                  "candidates over a pixel that succeeded; a sim dataset's attempts give the failures)")
      ->capture_default_str();
  cmd->add_option("--crop-size", f->crop_size, "Side of the image region the network sees [px]")->capture_default_str();
  cmd->add_option("--network-size", f->network_size,
                  "Side of the network input the region is resized to [px] (kept in the model file)")
      ->capture_default_str();
  cmd->add_option("--depth-scaling", f->depth_scaling,
                  "crop (depth min..max over the crop) or support (height above the fitted table; kept in the model file)")
      ->capture_default_str();
  cmd->add_option("--eval-crop", f->crop, "Validation crop: center or gt")->capture_default_str();
  cmd->add_option("--max-steps", f->max_steps, "Stop after this many steps (smoke runs)")->capture_default_str();
  cmd->add_option("--threads", f->threads, "LibTorch threads (0 = default)");
  cmd->add_option("--init", f->init, "Start from this model file's weights (fine-tuning)");
  cmd->add_option("--out", f->out, "Run folder")->required();
  cmd->add_flag("--resume", f->resume, "Continue from the run folder's checkpoint");
  cmd->callback([f] { Run(*f); });
}

}  // namespace nasgrasp::app
