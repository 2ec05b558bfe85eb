#pragma once
// The search space's convolutional cells (docs/search_space.md gives each letter's structure):
//   normal cells A-H keep [N,C,H,W]; reduction cells I-P map [N,C,H,W] -> [N,2C,H/2,W/2].
// The letters are stable: experiments and model files refer to them.

#include <torch/torch.h>

#include <string>

namespace nasgrasp {

/// Every cell is a module with forward(x).
struct CellImpl : torch::nn::Module {
  virtual torch::Tensor forward(torch::Tensor x) = 0;
};
TORCH_MODULE(Cell);

/// The normal cell `letter` (A-H) for C channels.
/// @throws std::invalid_argument for other letters.
std::shared_ptr<CellImpl> MakeNormalCell(char letter, int channels);
/// The reduction cell `letter` (I-P) taking C channels to 2C at half the resolution.
std::shared_ptr<CellImpl> MakeReductionCell(char letter, int channels);

/// One-line descriptions, for `nasgrasp model info` and the docs.
std::string DescribeCell(const std::string& name);

}  // namespace nasgrasp
