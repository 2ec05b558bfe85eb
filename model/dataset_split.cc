#include "model/dataset_split.h"

#include <algorithm>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

namespace nasgrasp {

SplitSpec SplitSpec::Parse(const std::string& text) {
  SplitSpec spec;
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ':')) parts.push_back(part);
  if (parts.empty() || parts.size() > 3) {
    throw std::invalid_argument("split '" + text + "': expected MODE[:FOLDS[:FOLD]], e.g. object:5:0");
  }
  spec.mode = parts[0];
  if (spec.mode != "image" && spec.mode != "object") {
    throw std::invalid_argument("split mode '" + spec.mode + "' unknown (valid: image, object)");
  }
  try {
    if (parts.size() > 1) spec.folds = std::stoi(parts[1]);
    if (parts.size() > 2) spec.fold = std::stoi(parts[2]);
  } catch (const std::exception&) {
    throw std::invalid_argument("split '" + text + "': FOLDS and FOLD must be integers");
  }
  return spec;
}

Split MakeSplit(const std::vector<GraspSampleRef>& refs, const SplitSpec& spec) {
  if (spec.folds < 2) throw std::invalid_argument("split folds must be >= 2");
  if (spec.fold < 0 || spec.fold >= spec.folds) {
    throw std::invalid_argument("split fold must be in 0.." + std::to_string(spec.folds - 1));
  }
  // Groups: one per sample (image-wise) or per object, in sorted order, then shuffled.
  std::map<std::string, std::vector<int>> groups;
  for (int i = 0; i < static_cast<int>(refs.size()); ++i) {
    groups[spec.mode == "object" ? refs[i].object : refs[i].id].push_back(i);
  }
  if (static_cast<int>(groups.size()) < spec.folds) {
    throw std::invalid_argument("split: " + std::to_string(groups.size()) + " " + spec.mode +
                                "s cannot fill " + std::to_string(spec.folds) + " folds");
  }
  std::vector<const std::vector<int>*> order;
  for (const auto& g : groups) order.push_back(&g.second);
  std::mt19937_64 rng(spec.seed);
  std::shuffle(order.begin(), order.end(), rng);
  Split split;
  for (std::size_t g = 0; g < order.size(); ++g) {
    auto& side = static_cast<int>(g % spec.folds) == spec.fold ? split.test : split.train;
    side.insert(side.end(), order[g]->begin(), order[g]->end());
  }
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.test.begin(), split.test.end());
  return split;
}

}  // namespace nasgrasp
