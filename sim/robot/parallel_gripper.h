#pragma once
// The parallel gripper of a multibody World::AddMultiBody built: its two finger joints, the one
// actuator that drives them (the right finger follows through the URDF's mimic gear), and the
// multibody's colliders sorted into fingers and the rest. The UR5 (sim/robot/robot.h) and the dataset
// labeller's floating gripper (sim/robot/floating_gripper.h) both carry one.

#include <string>
#include <utility>
#include <vector>

#include "sim/physics/world.h"

namespace nasgrasp {

struct RobotConfig;

class ParallelGripper {
 public:
  /// The surfaces of the multibody to build: the pads' friction on both fingers, link_friction on
  /// everything else. @throws std::runtime_error when the finger joints are missing.
  static std::vector<std::pair<std::string, ContactMaterial>> PadMaterials(const RobotDescription& robot,
                                                                         const RobotConfig& config);
  static ContactMaterial LinkMaterial(const RobotConfig& config);

  /// Opens the fingers fully (the caller updates the multibody's kinematics), adds the actuator.
  /// @throws std::runtime_error when the finger limits do not open gripper.stroke_m.
  ParallelGripper(World* world, const MultiBodyHandle& handle, const RobotConfig& config);

  /// Drives the actuator: positive speed opens [m/s per finger]; each pad pushes with at most
  /// force_limit_n.
  void Command(double speed_mps, double force_limit_n);
  double Opening() const;      ///< distance between the pads [m]
  double OpeningRate() const;  ///< [m/s]
  /// The force each pad pushes with during the last step [N]: half the actuator's force (it
  /// balances both pads' reactions), never above the force limit.
  double Force() const;
  /// Left minus right finger position [m]: 0 when the fingers move symmetrically.
  double FingerAsymmetry() const;
  /// Sets both fingers fully open at rest (a set-up step: it teleports).
  void ResetOpen();

  const std::vector<BodyId>& fingers() const { return fingers_; }
  const std::vector<BodyId>& non_fingers() const { return non_fingers_; }

 private:
  World* world_;
  const MultiBodyHandle& handle_;
  int left_link_ = -1;
  int right_link_ = -1;
  MotorId motor_;
  std::vector<BodyId> fingers_;
  std::vector<BodyId> non_fingers_;
};

}  // namespace nasgrasp
