#pragma once
// Model files: one file holds the weights and the architecture description (ArchSpec), so a file
// rebuilds its own network. Written to a temporary name and renamed: never half-written.

#include <memory>
#include <optional>
#include <string>

#include "model/grasp_network.h"

namespace nasgrasp {

/// @throws std::runtime_error naming the file when it cannot be written.
void SaveModel(const std::string& path, GraspNetworkImpl& network);

/// Rebuilds the network the file describes and loads its weights (in eval mode). With
/// `expected`, a file for another architecture is rejected.
/// @throws std::runtime_error naming the file: missing, truncated or corrupt, not a nasgrasp
///   model, an architecture other than expected, weights that do not fit the architecture.
std::shared_ptr<GraspNetworkImpl> LoadModel(const std::string& path,
                                            const std::optional<ArchSpec>& expected = std::nullopt);

/// A command's --depth-scaling override: replaces the network's depth scaling with the named
/// one (crop or support); an empty name keeps the model file's.
/// @throws std::invalid_argument naming an unknown scaling.
void OverrideDepthScaling(const std::string& name, GraspNetworkImpl* network);

}  // namespace nasgrasp
