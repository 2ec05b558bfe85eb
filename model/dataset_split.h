#pragma once
// Image-wise and object-wise splits with k-fold cross-validation. Deterministic in the seed.

#include <cstdint>
#include <string>
#include <vector>

#include "model/grasp_dataset.h"

namespace nasgrasp {

struct SplitSpec {
  std::string mode = "image";  ///< image: samples are shuffled; object: objects are
  int folds = 5;               ///< k of k-fold
  int fold = 0;                ///< which fold is the test set, 0 .. folds-1
  std::uint64_t seed = 0;
  /// "image:5:0" -> mode, folds, fold. @throws std::invalid_argument naming the part.
  static SplitSpec Parse(const std::string& text);
};

struct Split {
  std::vector<int> train, test;  ///< indices into the refs, ascending
};

/// @throws std::invalid_argument for a bad spec (fold out of range, too few objects).
Split MakeSplit(const std::vector<GraspSampleRef>& refs, const SplitSpec& spec);

}  // namespace nasgrasp
