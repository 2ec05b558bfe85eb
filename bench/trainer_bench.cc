// Trainer benchmark: steps per second of the trainer's optimisation step (batch 16, augmented
// examples made from the samples, forward, Smooth L1, backward, Adam) for model II, GG-CNN and
// GR-ConvNet with the shipped recipes' inputs, in the plain layout (the baseline) and in the
// default one (GraspNetworkImpl::channels_last), measured in the same run on the same batches;
// then the examples per second the augmentation makes, and the largest difference between the two
// layouts' maps. One LibTorch thread and the allocator set-up of the nasgrasp binary, as the
// training scripts run.
// Usage: trainer_bench [--data sim:DIR] [--steps N]   (default: synthetic 640x480 scenes)

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "common/memory_tuning.h"
#include "model/grasp_dataset.h"
#include "model/memory_release.h"
#include "model/trainer.h"
#include "model/training_example.h"

namespace nasgrasp {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBatch = 16;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// A camera's view of a table 0.7 m away with a 6 cm box on it and 100 positives across the box:
// the size, depth range and label count of a simulated scene (sim_v10: 105.8 positives a scene).
GraspSample SyntheticScene(int index) {
  std::mt19937_64 rng(index);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GraspSample s;
  s.ref.id = "synthetic_" + std::to_string(index);
  s.rgb = cv::Mat(480, 640, CV_8UC3);
  cv::randu(s.rgb, cv::Scalar::all(0), cv::Scalar::all(255));
  s.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.7f));
  const int u0 = 260 + static_cast<int>(80 * unit(rng)), v0 = 180 + static_cast<int>(60 * unit(rng));
  s.depth(cv::Rect(u0, v0, 90, 60)).setTo(0.64f);
  for (int k = 0; k < 100; ++k) {
    GraspRectangle r;
    r.u = u0 + 90 * unit(rng);
    r.v = v0 + 60 * unit(rng);
    r.angle_rad = M_PI * (unit(rng) - 0.5);
    r.opening_px = 40 + 30 * unit(rng);
    r.jaw_px = 20;
    s.positives.push_back(r);
  }
  return s;
}

std::vector<GraspSample> Samples(const std::string& data, int n) {
  std::vector<GraspSample> samples;
  if (data.empty()) {
    for (int i = 0; i < n; ++i) samples.push_back(SyntheticScene(i));
    return samples;
  }
  const auto refs = IndexDataset(data);
  for (int i = 0; static_cast<int>(samples.size()) < n && i < static_cast<int>(refs.size()); ++i) {
    GraspSample s = LoadSample(refs[(i * 7919) % refs.size()]);
    if (!s.positives.empty()) samples.push_back(std::move(s));
  }
  return samples;
}

// Batch `b` as the trainer makes it: augmented examples, one stream per example.
TrainingBatch MakeBatch(const std::vector<GraspSample>& samples, const ArchSpec& spec, int b) {
  ExampleConfig view;
  view.augment.enabled = true;
  std::vector<int> indices;
  for (int k = 0; k < kBatch; ++k) indices.push_back((b * kBatch + k) % samples.size());
  return MakeTrainingBatch(samples, indices, spec, view, b);
}

double ExampleRate(const std::vector<GraspSample>& samples, const ArchSpec& spec, int steps) {
  const auto t0 = Clock::now();
  for (int b = 0; b < steps; ++b) MakeBatch(samples, spec, b);
  return steps * kBatch / Seconds(t0);
}

// Steps per second, each making its batch then stepping as the trainer does, after one warm-up
// step, from the same initial weights.
double StepRate(const ArchSpec& spec, bool channels_last, const std::vector<GraspSample>& samples, int steps) {
  torch::manual_seed(0);
  auto network = BuildNetwork(spec);
  network->channels_last = channels_last;
  network->train();
  torch::optim::Adam optimizer(network->parameters(), torch::optim::AdamOptions(1e-3));
  const TrainingBatch warm_up = MakeBatch(samples, spec, 0);
  OptimiserStep(*network, optimizer, warm_up.x, warm_up.y);
  const auto t0 = Clock::now();
  for (int b = 1; b <= steps; ++b) {
    const TrainingBatch batch = MakeBatch(samples, spec, b);
    OptimiserStep(*network, optimizer, batch.x, batch.y);
  }
  const double rate = steps / Seconds(t0);
  ReleaseFreedMemory();  // as the trainer does every 16 steps
  return rate;
}

// The largest absolute difference between the two layouts' maps on one batch, same weights.
double LayoutDifference(const ArchSpec& spec, const torch::Tensor& x) {
  torch::manual_seed(0);
  auto network = BuildNetwork(spec);
  network->eval();
  torch::NoGradGuard no_grad;
  network->channels_last = false;
  const GraspMaps plain = network->forward(x);
  network->channels_last = true;
  const GraspMaps fast = network->forward(x);
  double worst = 0.0;
  for (const auto& [a, b] : {std::pair{plain.quality, fast.quality}, {plain.cos2, fast.cos2},
                             {plain.sin2, fast.sin2}, {plain.width, fast.width}}) {
    worst = std::max(worst, (a - b).abs().max().item<double>());
  }
  return worst;
}

}  // namespace
}  // namespace nasgrasp

int main(int argc, char** argv) {
  using namespace nasgrasp;
  std::string data;
  int steps = 4;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--data") == 0) data = argv[i + 1];
    if (std::strcmp(argv[i], "--steps") == 0) steps = std::max(2, std::atoi(argv[i + 1]));
  }
  KeepFreedMemory();
  torch::set_num_threads(1);
  const std::vector<GraspSample> samples = Samples(data, 64);
  if (samples.empty()) {
    std::fprintf(stderr, "trainer_bench: %s holds no sample with a positive grasp\n", data.c_str());
    return 1;
  }
  std::printf("trainer step, batch %d, 1 thread, %s (%zu samples)\n", kBatch,
              data.empty() ? "synthetic scenes" : data.c_str(), samples.size());
  std::printf("%-34s %12s %12s %8s %12s %12s\n", "network (recipe's input)", "plain st/s", "default st/s",
              "ratio", "examples/s", "max |diff|");
  struct Case {
    const char* label;
    ArchSpec spec;
  };
  ArchSpec model_two, ggcnn, grconvnet;
  model_two.depth_scaling = ggcnn.depth_scaling = grconvnet.depth_scaling = DepthScaling::kSupport;
  ggcnn.arch = "ggcnn";
  ggcnn.input = "depth";
  grconvnet.arch = "grconvnet";
  grconvnet.input_size = 112;
  for (const Case& c : {Case{"model II (RGB-D 224)", model_two}, Case{"GG-CNN (depth 224)", ggcnn},
                        Case{"GR-ConvNet (RGB-D 224 at 112)", grconvnet}}) {
    const double plain = StepRate(c.spec, false, samples, steps);
    const double fast = StepRate(c.spec, true, samples, steps);
    std::printf("%-34s %12.3f %12.3f %8.2f %12.1f %12.2e\n", c.label, plain, fast, fast / plain,
                ExampleRate(samples, c.spec, steps), LayoutDifference(c.spec, MakeBatch(samples, c.spec, 0).x));
  }
  return 0;
}
