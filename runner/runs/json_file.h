#pragma once
// Reading a JSON file of a run folder or a baseline (summary.json, results/*.json).

#include <string>

#include <nlohmann/json.hpp>

namespace nasgrasp {

/// The JSON in `path`; `what` says in an error what the file was meant to be.
/// @throws std::runtime_error naming the file when it cannot be read or is not JSON.
nlohmann::json ReadJsonFile(const std::string& path, const std::string& what);

}  // namespace nasgrasp
