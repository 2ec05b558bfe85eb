#include "model/zero_cost.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "model/flops.h"
#include "model/trainer.h"

namespace nasgrasp {
namespace {

torch::Tensor MapSum(const GraspMaps& m) { return m.quality.sum() + m.cos2.sum() + m.sin2.sum() + m.width.sum(); }

std::shared_ptr<GraspNetworkImpl> Fresh(const ArchSpec& spec, std::uint64_t seed) {
  torch::manual_seed(seed);
  return BuildNetwork(spec);
}

double GradNorm(const ArchSpec& spec, std::uint64_t seed, const torch::Tensor& x, const torch::Tensor& y) {
  auto network = Fresh(spec, seed);
  network->train();
  GraspLoss(network->forward(x), y).backward();
  double sum = 0.0;
  for (const auto& p : network->parameters()) {
    if (p.grad().defined()) sum += p.grad().norm().item<double>();
  }
  return sum;
}

// In double, the floating-point tensors only: Module::to(dtype) would also convert the index
// buffers of the window attention, which must stay integers.
void ToDouble(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (auto& p : module.parameters()) p.set_data(p.to(torch::kFloat64));
  for (auto& b : module.buffers()) {
    if (b.is_floating_point()) b.set_data(b.to(torch::kFloat64));
  }
}

double Log10Synflow(const ArchSpec& spec, std::uint64_t seed, const torch::Tensor& x) {
  auto network = Fresh(spec, seed);
  ToDouble(*network);
  network->eval();
  {
    torch::NoGradGuard no_grad;
    for (auto& p : network->parameters()) p.abs_();
  }
  const torch::Tensor ones = torch::ones({1, x.size(1), x.size(2), x.size(3)}, torch::kFloat64);
  MapSum(network->forward(ones)).backward();
  double sum = 0.0;
  for (const auto& p : network->parameters()) {
    if (p.grad().defined()) sum += (p * p.grad()).abs().sum().item<double>();
  }
  return sum > 0 ? std::log10(sum) : -std::numeric_limits<double>::infinity();
}

double JacobCov(const ArchSpec& spec, std::uint64_t seed, const torch::Tensor& x) {
  auto network = Fresh(spec, seed);
  network->train();
  const torch::Tensor input = x.detach().clone().requires_grad_(true);
  MapSum(network->forward(input)).backward();
  const torch::Tensor jacobian = input.grad().reshape({x.size(0), -1}).to(torch::kFloat64);
  const torch::Tensor centred = jacobian - jacobian.mean(1, true);
  const torch::Tensor norms = centred.norm(2, 1, true).clamp_min(1e-300);
  const torch::Tensor unit = centred / norms;
  const torch::Tensor correlation = unit.matmul(unit.t());
  const torch::Tensor v = torch::linalg_eigvalsh(correlation);
  constexpr double k = 1e-5;
  return -(torch::log(v + k) + 1.0 / (v + k)).sum().item<double>();
}

}  // namespace

ZeroCostScores ScoreZeroCost(const ArchSpec& spec, const torch::Tensor& x, const torch::Tensor& y,
                             std::uint64_t seed) {
  if (x.dim() != 4 || x.size(0) < 2 || x.size(1) != spec.input_channels()) {
    throw std::invalid_argument("zero-cost scores need a batch of at least 2 images with " +
                                std::to_string(spec.input_channels()) + " channels, got " +
                                (x.dim() == 4 ? std::to_string(x.size(0)) + " images of " + std::to_string(x.size(1)) +
                                                    " channels"
                                              : std::to_string(x.dim()) + " dimensions"));
  }
  ZeroCostScores scores;
  scores.grad_norm = GradNorm(spec, seed, x, y);
  scores.log10_synflow = Log10Synflow(spec, seed, x);
  scores.jacob_cov = JacobCov(spec, seed, x);
  auto network = Fresh(spec, seed);
  scores.params = CountParameters(*network);
  scores.flops = CountFlops(*network, x.size(2), x.size(3));
  return scores;
}

}  // namespace nasgrasp
