// `nasgrasp eval`: the rectangle metric of one or more models on a dataset split; with several
// models per side (--model A1,A2 --against B1,B2, e.g. one per seed) also mean +- std and a
// paired t-test between the two sides.

#include <torch/torch.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "model/evaluation.h"
#include "model/model_file.h"
#include "common/statistics.h"
#include "model/trainer.h"

namespace nasgrasp::app {
namespace {

struct EvalFlags {
  std::string models, against, data, split, crop = "center", depth, per_sample, depth_scaling;
  int crop_size = 224;
  std::uint64_t seed = 0;
  bool json = false;
};

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

nlohmann::json ResultJson(const std::string& model, const EvalResult& r) {
  return {{"model", model}, {"n", r.n}, {"correct", r.correct}, {"accuracy", r.accuracy},
          {"mean_iou", r.mean_iou}, {"fps", r.fps}, {"params", r.parameters}};
}

void Run(const EvalFlags& f) {
  auto refs = IndexDataset(f.data, f.depth);
  std::vector<int> indices;
  if (f.split.empty()) {
    for (int i = 0; i < static_cast<int>(refs.size()); ++i) indices.push_back(i);
  } else {
    SplitSpec spec = SplitSpec::Parse(f.split);
    spec.seed = f.seed;
    indices = MakeSplit(refs, spec).test;
  }
  std::vector<GraspSample> samples;
  int unlabelled = 0;
  for (auto& s : LoadSamples(refs, indices)) {
    if (s.positives.empty()) {
      ++unlabelled;  // no positive grasp: nothing to score against
      continue;
    }
    samples.push_back(std::move(s));
  }
  EvalConfig config;
  config.crop = f.crop;
  config.crop_size = f.crop_size;
  auto evaluate_all = [&](const std::string& list, nlohmann::json* out, std::vector<double>* accuracies) {
    for (const auto& path : SplitCommas(list)) {
      auto network = LoadModel(path);
      OverrideDepthScaling(f.depth_scaling, network.get());
      const EvalResult r = Evaluate(*network, samples, config);
      out->push_back(ResultJson(path, r));
      accuracies->push_back(r.accuracy);
      if (!f.per_sample.empty()) {
        std::ofstream csv(f.per_sample, std::ios::app);
        for (const auto& s : r.samples) {
          csv << path << "," << s.id << "," << s.correct << "," << s.iou << "," << s.top.u << "," << s.top.v << ","
              << s.top.angle_rad << "," << s.top.opening_px << "\n";
        }
      }
    }
  };
  nlohmann::json j{{"data", f.data}, {"split", f.split.empty() ? "all" : f.split}, {"crop", f.crop},
                   {"crop_size", f.crop_size}, {"samples_without_grasps", unlabelled}};
  if (!f.depth_scaling.empty()) j["depth_scaling_override"] = f.depth_scaling;
  j["models"] = nlohmann::json::array();
  std::vector<double> a, b;
  evaluate_all(f.models, &j["models"], &a);
  const MeanStd ma = ComputeMeanStd(a);
  j["mean"] = ma.mean;
  j["std"] = ma.std;
  if (!f.against.empty()) {
    j["against"] = nlohmann::json::array();
    evaluate_all(f.against, &j["against"], &b);
    const MeanStd mb = ComputeMeanStd(b);
    j["against_mean"] = mb.mean;
    j["against_std"] = mb.std;
    if (a.size() == b.size() && a.size() >= 2) {
      const TTestResult t = PairedTTest(a, b);
      j["paired_t"] = {{"t", t.t}, {"dof", t.dof}, {"p", t.p_two_sided}};
    }
  }
  if (f.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& m : j["models"]) {
    std::printf("%s: %d/%d correct = %.1f%%, mean IoU %.3f, %.1f images/s, %lld params (crop %s)\n",
                m["model"].get<std::string>().c_str(), m["correct"].get<int>(), m["n"].get<int>(),
                100 * m["accuracy"].get<double>(), m["mean_iou"].get<double>(), m["fps"].get<double>(),
                static_cast<long long>(m["params"].get<std::int64_t>()), f.crop.c_str());
  }
  if (a.size() > 1) std::printf("mean %.1f%% +- %.1f%% over %zu models\n", 100 * ma.mean, 100 * ma.std, a.size());
  if (j.contains("against")) {
    for (const auto& m : j["against"]) {
      std::printf("against %s: %d/%d = %.1f%%\n", m["model"].get<std::string>().c_str(), m["correct"].get<int>(),
                  m["n"].get<int>(), 100 * m["accuracy"].get<double>());
    }
    if (j.contains("paired_t")) {
      std::printf("paired t-test: t = %.3f, dof %d, two-sided p = %.4f\n", j["paired_t"]["t"].get<double>(),
                  j["paired_t"]["dof"].get<int>(), j["paired_t"]["p"].get<double>());
    }
  }
}

}  // namespace

void RegisterEvalCommand(CLI::App* app) {
  auto f = std::make_shared<EvalFlags>();
  auto* cmd = app->add_subcommand("eval", "Rectangle-metric accuracy of models on a dataset");
  cmd->add_option("--model", f->models, "Model file(s), comma-separated (e.g. one per seed)")->required();
  cmd->add_option("--against", f->against, "Model file(s) to compare with (paired t-test by position)");
  cmd->add_option("--data", f->data, "cornell:DIR, jacquard:DIR or sim:DIR")->required();
  cmd->add_option("--split", f->split, "MODE:FOLDS:FOLD: score its test fold only (default: every sample)");
  cmd->add_option("--seed", f->seed, "Seed of the split")->capture_default_str();
  cmd->add_option("--crop", f->crop, "gt (published: centred on the labels) or center (no labels)")
      ->capture_default_str();
  cmd->add_option("--crop-size", f->crop_size, "Image pixels the network sees")->capture_default_str();
  cmd->add_option("--depth", f->depth, "Jacquard/sim depth: perfect or stereo");
  cmd->add_option("--depth-scaling", f->depth_scaling,
                  "Override the model's depth scaling (crop or support), e.g. to see what it does to a model "
                  "trained with the other");
  cmd->add_option("--per-sample", f->per_sample, "Append one CSV row per sample to this file");
  cmd->add_flag("--json", f->json, "Print JSON");
  cmd->callback([f] { Run(*f); });
}

}  // namespace nasgrasp::app
