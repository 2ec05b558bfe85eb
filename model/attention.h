#pragma once
// The six attention cells of the search space. Each keeps [N,C,H,W]; docs/search_space.md gives
// the structure of each and its source paper.

#include <torch/torch.h>

#include <string>

#include "model/cells.h"

namespace nasgrasp {

/// SE, CBAM, EMA, TMHSA, SC2A or TKSA for C channels.
/// @throws std::invalid_argument for other names (listing the valid ones).
std::shared_ptr<CellImpl> MakeAttentionCell(const std::string& name, int channels);

/// The names, in the stable order used by the search.
const std::vector<std::string>& AttentionCellNames();

/// CBAM as a plain module, reused by the RSC block. [N,C,H,W] -> [N,C,H,W]
std::shared_ptr<CellImpl> MakeCbam(int channels);

}  // namespace nasgrasp
