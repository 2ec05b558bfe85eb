#include "runner/runs/json_file.h"

#include <fstream>
#include <stdexcept>

namespace nasgrasp {

nlohmann::json ReadJsonFile(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open " + what);
  try {
    nlohmann::json j;
    file >> j;
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace nasgrasp
