#include "sim/grasp_outcome.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace nasgrasp {
namespace {

constexpr std::array<std::pair<FailureReason, const char*>, 8> kNames{{
    {FailureReason::kNone, "none"},
    {FailureReason::kUnreachable, "unreachable"},
    {FailureReason::kCollision, "collision"},
    {FailureReason::kMissed, "missed"},
    {FailureReason::kSlipped, "slipped"},
    {FailureReason::kDropped, "dropped"},
    {FailureReason::kUnstable, "unstable"},
    {FailureReason::kDamaged, "damaged"},
}};

}  // namespace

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
