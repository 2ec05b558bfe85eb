// `nasgrasp model`: the detector's architecture (`info`) and speed (`bench`).

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "model/cells.h"
#include "model/flops.h"
#include "model/grasp_network.h"
#include "model/model_file.h"
#include "model/rsc_block.h"

namespace nasgrasp::app {
namespace {

ArchSpec SpecFor(const std::string& arch, const std::string& input, const std::string& rsc) {
  ArchSpec spec;
  spec.arch = arch;
  spec.input = input.empty() ? (arch == "ggcnn" ? "depth" : "rgbd") : input;
  spec.rsc = ParseRscVariant(rsc);
  spec.Validate();
  return spec;
}

void Info(const std::string& arch, const std::string& model, const std::string& input,
          const std::string& rsc, bool json) {
  if (arch.empty() == model.empty()) throw std::invalid_argument("give exactly one of --arch and --model");
  std::shared_ptr<GraspNetworkImpl> net =
      model.empty() ? BuildNetwork(SpecFor(arch, input, rsc)) : LoadModel(model);
  nlohmann::json j;
  j["arch"] = net->spec.arch;
  j["input"] = net->spec.input;
  j["rsc"] = RscVariantName(net->spec.rsc);
  j["depth_scaling"] = DepthScalingName(net->spec.depth_scaling);
  j["params"] = CountParameters(*net);
  // What one detection costs: the network runs at the input size it was trained at.
  const int size = net->spec.input_size;
  j["input_size"] = size;
  j["flops"] = CountFlops(*net, size, size);
  j["flops_input"] = "1x" + std::to_string(net->spec.input_channels()) + "x" + std::to_string(size) + "x" +
                     std::to_string(size);
  nlohmann::json layers = nlohmann::json::array();
  for (const auto& child : net->named_children()) {
    std::string name = child.key();
    const auto underscore = name.find('_');
    const std::string cell = underscore == std::string::npos ? name : name.substr(underscore + 1);
    layers.push_back({{"name", name},
                      {"params", CountParameters(*child.value())},
                      {"structure", name.rfind("rsc", 0) == 0 ? DescribeRsc(net->spec.rsc) : DescribeCell(cell)}});
  }
  j["layers"] = layers;
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "arch " << j["arch"].get<std::string>() << " (input " << j["input"].get<std::string>()
            << ", RSC " << j["rsc"].get<std::string>() << ", depth scaling " << j["depth_scaling"].get<std::string>()
            << "): " << j["params"].get<int64_t>() << " parameters, " << j["flops"].get<double>() / 1e9
            << " GFLOPs per " << size << "x" << size << " input\n";
  for (const auto& layer : layers) {
    std::printf("  %-14s %9lld  %s\n", layer["name"].get<std::string>().c_str(),
                static_cast<long long>(layer["params"].get<int64_t>()),
                layer["structure"].get<std::string>().c_str());
  }
}

double MedianForwardMs(GraspNetworkImpl& net, int repeats) {
  torch::NoGradGuard no_grad;
  net.eval();
  const auto x = torch::rand({1, net.spec.input_channels(), 224, 224});
  for (int i = 0; i < 3; ++i) net.Predict(x);  // warm-up: allocations, kernels
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    net.Predict(x);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void Bench(const std::vector<std::string>& archs, int threads, int repeats, bool json) {
  if (archs.empty()) throw std::invalid_argument("give at least one --arch");
  torch::set_num_threads(threads);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& arch : archs) {
    auto net = BuildNetwork(SpecFor(arch, "", "full"));
    out.push_back({{"arch", arch}, {"params", CountParameters(*net)},
                   {"median_ms", MedianForwardMs(*net, repeats)}, {"threads", threads},
                   {"input", "1x" + std::to_string(net->spec.input_channels()) + "x224x224"}});
  }
  const double base = out[0]["median_ms"].get<double>();
  for (auto& row : out) row["ratio_to_first"] = row["median_ms"].get<double>() / base;
  if (json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%-22s %10s %12s %14s\n", "arch", "params", "median ms", "vs first");
  for (const auto& row : out) {
    std::printf("%-22s %10lld %12.2f %14.2f\n", row["arch"].get<std::string>().c_str(),
                static_cast<long long>(row["params"].get<int64_t>()), row["median_ms"].get<double>(),
                row["ratio_to_first"].get<double>());
  }
  std::printf("(%d threads, one 224x224 image, median of %d forward passes)\n", threads, repeats);
}

void Init(const std::string& arch, const std::string& input, const std::string& rsc,
          const std::string& out, std::uint64_t seed) {
  torch::manual_seed(seed);
  auto net = BuildNetwork(SpecFor(arch, input, rsc));
  net->eval();
  SaveModel(out, *net);
  std::cout << "wrote an untrained " << net->spec.Serialize() << " (" << CountParameters(*net)
            << " parameters, seed " << seed << ") to " << out << "\n";
}

}  // namespace

void RegisterModelCommand(CLI::App* app) {
  auto* cmd = app->add_subcommand("model", "The grasp detector: info, bench");
  cmd->require_subcommand(1);

  struct InfoFlags {
    std::string arch, model, input, rsc = "full";
    bool json = false;
  };
  auto info = std::make_shared<InfoFlags>();
  auto* info_cmd = cmd->add_subcommand("info", "Architecture, parameters and a layer summary");
  info_cmd->add_option("--arch", info->arch, "A genome like B,H,SE,L,A,H,SE,K, or ggcnn, grconvnet");
  info_cmd->add_option("--model", info->model, "A model file instead");
  info_cmd->add_option("--input", info->input, "rgbd, depth or rgb (default rgbd; ggcnn: depth)");
  info_cmd->add_option("--rsc", info->rsc, "RSC variant: full, conv, swin, none")->capture_default_str();
  info_cmd->add_flag("--json", info->json, "Print JSON");
  info_cmd->callback([info] { Info(info->arch, info->model, info->input, info->rsc, info->json); });

  struct BenchFlags {
    std::vector<std::string> archs;
    int threads = 2, repeats = 30;
    bool json = false;
  };
  auto bench = std::make_shared<BenchFlags>();
  auto* bench_cmd = cmd->add_subcommand("bench", "Median forward time of each architecture, in one process");
  bench_cmd->add_option("--arch", bench->archs, "Architectures to time (repeatable)")->required();
  bench_cmd->add_option("--threads", bench->threads, "LibTorch threads")->capture_default_str();
  bench_cmd->add_option("--repeats", bench->repeats, "Timed forward passes per architecture")->capture_default_str();
  bench_cmd->add_flag("--json", bench->json, "Print JSON");
  bench_cmd->callback([bench] { Bench(bench->archs, bench->threads, bench->repeats, bench->json); });

  struct InitFlags {
    std::string arch = kModelTwo, input, rsc = "full", out;
    std::uint64_t seed = 0;
  };
  auto init = std::make_shared<InitFlags>();
  auto* init_cmd = cmd->add_subcommand("init", "Write a model file with freshly initialised weights");
  init_cmd->add_option("--arch", init->arch, "Architecture")->capture_default_str();
  init_cmd->add_option("--input", init->input, "rgbd, depth or rgb");
  init_cmd->add_option("--rsc", init->rsc, "RSC variant")->capture_default_str();
  init_cmd->add_option("--seed", init->seed, "Initialisation seed")->capture_default_str();
  init_cmd->add_option("--out", init->out, "Model file to write")->required();
  init_cmd->callback([init] { Init(init->arch, init->input, init->rsc, init->out, init->seed); });
}

}  // namespace nasgrasp::app
