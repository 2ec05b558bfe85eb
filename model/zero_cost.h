#pragma once
// Zero-cost scores of an untrained network: what a search can rank candidates by without
// training them, to be validated against a reference training like any proxy.
// - grad_norm: the sum over parameters of the L2 norm of the training loss's gradient on a batch
//   (Abdelfattah et al. 2021).
// - synflow: sum over parameters of |theta * dR/dtheta|, R the sum of the maps for an all-ones
//   input with every weight replaced by its absolute value, in double, batch norm in evaluation
//   mode (identity at initialisation); data-free (Tanaka et al. 2020). Reported as its log10,
//   as it spans hundreds of orders of magnitude.
// - jacob_cov: from the per-image input gradients of the summed maps on a batch, the
//   eigenvalues v of their correlation matrix, -sum(log(v + k) + 1 / (v + k)), k = 1e-5
//   (Mellor et al. 2021); higher means images the network tells apart better.
// - params and FLOPs, the baselines any proxy must beat.

#include <torch/torch.h>

#include <cstdint>

#include "model/grasp_network.h"

namespace nasgrasp {

struct ZeroCostScores {
  double grad_norm = 0.0, log10_synflow = 0.0, jacob_cov = 0.0;
  std::int64_t params = 0;
  double flops = 0.0;  ///< one image at the batch's size
};

/// The scores of a freshly initialised `spec` (weights from `seed`) on a batch: inputs x
/// [B,C,S,S] and targets y [B,4,S,S] as the trainer makes them. @throws std::invalid_argument for
/// a batch of fewer than 2 images or of the wrong channels.
ZeroCostScores ScoreZeroCost(const ArchSpec& spec, const torch::Tensor& x, const torch::Tensor& y,
                             std::uint64_t seed);

}  // namespace nasgrasp
