#pragma once
// The Res-Swin-CNN (RSC) block (paper, section 3.1): the input [N,C,H,W] splits into a
// convolution-residual branch (local detail) and a Swin-Transformer branch (window and shifted-
// window multi-head self-attention, global context) on C/2 channels each; the branches are
// concatenated, refined by CBAM and fused by a 1x1 convolution, with a residual connection.

#include <torch/torch.h>

#include "model/cells.h"

namespace nasgrasp {

/// The RSC ablation of the paper's table 5.
enum class RscVariant { kFull, kConvOnly, kSwinOnly, kNone };

/// "full", "conv", "swin", "none". @throws std::invalid_argument listing them.
RscVariant ParseRscVariant(const std::string& text);
std::string RscVariantName(RscVariant variant);
/// One line on what a block of `variant` holds, for `nasgrasp model info`.
std::string DescribeRsc(RscVariant variant);

struct RscBlockImpl : torch::nn::Module {
  /// `window` tokens per window side (7 for 56x56 maps); `heads` for the attention.
  RscBlockImpl(int channels, RscVariant variant, int window = 7, int heads = 2);
  torch::Tensor forward(torch::Tensor x);  // [N,C,H,W] -> [N,C,H,W]

  RscVariant variant_;
  int channels_;
  std::shared_ptr<torch::nn::Module> conv_branch_, swin_branch_;
  std::shared_ptr<CellImpl> cbam_;
  torch::nn::Conv2d fuse_{nullptr};
};
TORCH_MODULE(RscBlock);

}  // namespace nasgrasp
