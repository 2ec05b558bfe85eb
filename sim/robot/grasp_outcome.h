#pragma once
// The fixed list of grasp outcomes. docs/grasp_outcomes.md explains each one.

#include <string>
#include <vector>

namespace nasgrasp {

enum class FailureReason {
  kNone,         ///< success
  kUnreachable,  ///< no IK solution within the joint limits along the planned path
  kCollision,    ///< the robot hit the table or pushed the object before closing
  kMissed,       ///< the fingers closed on nothing
  kSlipped,      ///< held after closing but not lifted with the gripper
  kDropped,      ///< lifted, then lost during the hold (or shake)
  kUnstable,     ///< the simulation went numerically wrong (NaN, exploding velocity)
  kDamaged,      ///< a deformable object was squeezed past its damage threshold
  kNoGrasp,      ///< the detector found no grasp (or failed), so nothing was executed
  kDoubleLift,   ///< clutter: more than one object was lifted and held at once
};

/// Every name, in the order of the enum ("none" first).
std::vector<std::string> ReasonNames();
/// "none", "unreachable", "collision", ...
std::string ReasonName(FailureReason reason);
/// @throws std::invalid_argument listing the valid names.
FailureReason ParseReason(const std::string& name);

}  // namespace nasgrasp
