#pragma once
// The small generated dataset the runner tests share: two scenes (seed 11), six planned
// candidates each, at most two positives re-tested.

#include <string>

#include "runner/dataset/dataset_generator.h"

namespace nasgrasp::testing {

inline DatasetGeneratorConfig SmallDatasetConfig(const std::string& out_dir) {
  DatasetGeneratorConfig config;
  config.out_dir = out_dir;
  config.scenes = 2;
  config.seed = 11;
  config.candidates.planned = 6;
  config.candidates.max_draws = 30;
  config.max_retests = 2;
  return config;
}

}  // namespace nasgrasp::testing
