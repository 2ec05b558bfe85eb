#include "sim/robot/grasp_outcome.h"

#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace nasgrasp {
namespace {

constexpr std::array<std::pair<FailureReason, const char*>, 10> kNames{{
    {FailureReason::kNone, "none"},
    {FailureReason::kUnreachable, "unreachable"},
    {FailureReason::kCollision, "collision"},
    {FailureReason::kMissed, "missed"},
    {FailureReason::kSlipped, "slipped"},
    {FailureReason::kDropped, "dropped"},
    {FailureReason::kUnstable, "unstable"},
    {FailureReason::kDamaged, "damaged"},
    {FailureReason::kNoGrasp, "no_grasp"},
    {FailureReason::kDoubleLift, "double_lift"},
}};

}  // namespace

std::vector<std::string> ReasonNames() {
  std::vector<std::string> names;
  for (const auto& [value, name] : kNames) names.push_back(name);
  return names;
}

std::string ReasonName(FailureReason reason) {
  for (const auto& [value, name] : kNames) {
    if (value == reason) return name;
  }
  return "unknown";
}

FailureReason ParseReason(const std::string& name) {
  std::string valid;
  for (const auto& [value, text] : kNames) {
    if (name == text) return value;
    valid += (valid.empty() ? "" : ", ") + std::string(text);
  }
  throw std::invalid_argument("unknown grasp outcome reason '" + name + "' (valid: " + valid + ")");
}

}  // namespace nasgrasp
