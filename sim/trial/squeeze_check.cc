#include "sim/trial/squeeze_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nasgrasp {

SqueezeReport SqueezeSoftObject(const ObjectSpec& object, double force_limit_n,
                                double release_time_s, TrialConfig config) {
  if (!object.soft || !object.grasp_hint) {
    throw std::invalid_argument("object '" + object.name +
                                "' is not a soft object with a hand-picked grasp");
  }
  config.robot.gripper.force_limit_n = force_limit_n;
  config.sequence.lift_height_m = 0.005;
  config.sequence.hold_time_s = 0.3;
  World world(WorldConfigFor(object, config.world));
  Robot robot(&world, config.robot, JointVector::Zero());
  const JointVector q_home = MoveToHome(&robot, config.sequence);
  const PlacedObject placed = PlaceObject(&world, object, 0.5, 0.0, 0.0);
  const BodyId id = placed.body_ids.front();
  SqueezeReport report;
  report.force_limit_n = force_limit_n;
  auto step = [&]() {
    if (auto problem = world.Step()) throw std::runtime_error("simulation unstable: " + *problem);
  };
  const int settle_steps = static_cast<int>(std::ceil(config.settle_time_s / world.time_step_s()));
  for (int k = 0; k < settle_steps; ++k) {
    robot.CommandArm(q_home, JointVector::Zero());
    step();
  }
  const GraspCommand command = HintedGrasp(*object.grasp_hint, placed.X_WO(), robot.config().gripper.stroke_m);
  const Eigen::Vector3d closing(std::cos(command.yaw), std::sin(command.yaw), 0.0);
  report.rest_width_m = world.SoftBodyExtent(id, closing);
  report.rest_stretch = world.SoftBodyMaxLinkStretch(id);

  const GraspResult grasp = ExecuteGrasp(&world, &robot, placed.target, command, config.sequence);
  report.outcome = ReasonName(grasp.reason);
  report.detail = grasp.detail;
  report.damaged = grasp.reason == FailureReason::kDamaged;
  report.peak_grip_force_n = grasp.max_grip_force_n;
  // The pads touch the surface one collision margin away from it.
  report.squeezed_width_m = grasp.final_opening_m - 2.0 * object.soft->margin_m;
  report.compression = 1.0 - report.squeezed_width_m / report.rest_width_m;

  // Let go where the arm is: open the pads and wait.
  const JointVector q_hold = robot.ArmPositions();
  const int release_steps = static_cast<int>(std::ceil(release_time_s / world.time_step_s()));
  for (int k = 0; k < release_steps; ++k) {
    robot.CommandArm(q_hold, JointVector::Zero());
    robot.CommandGripper(config.robot.gripper.open_speed_mps, config.robot.gripper.force_limit_n);
    step();
  }
  report.residual_stretch = world.SoftBodyMaxLinkStretch(id);
  report.steps = settle_steps + grasp.steps + release_steps;
  return report;
}

double CompressionUnderPlate(const ObjectSpec& object, double plate_mass_kg, double duration_s) {
  if (!object.soft) throw std::invalid_argument("object '" + object.name + "' is not a soft object");
  World world(WorldConfigFor(object, WorldConfig{}));
  const PlacedObject placed = PlaceObject(&world, object, 0.5, 0.0, 0.0);
  const BodyId id = placed.body_ids.front();
  auto step = [&]() {
    if (auto problem = world.Step()) throw std::runtime_error("simulation unstable: " + *problem);
  };
  for (int k = 0; k < static_cast<int>(std::ceil(0.5 / world.time_step_s())); ++k) step();
  Eigen::Vector3d lo, hi;
  world.SoftBodyBounds(id, &lo, &hi);
  ShapeDesc plate;
  plate.kind = ShapeDesc::Kind::kBox;
  plate.box_size = Eigen::Vector3d(hi.x() - lo.x() + 0.04, hi.y() - lo.y() + 0.04, 0.01);
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  // Its bottom one soft margin above the top nodes: resting on the surface without a drop.
  const double rest_z = hi.z() + object.soft->margin_m + 0.5 * plate.box_size.z();
  X_WP.translation() = Eigen::Vector3d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), rest_z);
  ContactMaterial material;
  material.friction = 0.8;
  const BodyId plate_id = world.AddRigidBody("plate", {plate}, plate_mass_kg, X_WP, material);
  // The plate settles with a slow oscillation (the material's damping is light): its height is
  // averaged over the second half of the run.
  const int steps = static_cast<int>(std::ceil(duration_s / world.time_step_s()));
  double sum = 0.0;
  int counted = 0;
  for (int k = 0; k < steps; ++k) {
    step();
    if (2 * k >= steps) {
      sum += world.RigidBodyPose(plate_id).translation().z();
      ++counted;
    }
  }
  return rest_z - sum / counted;
}

}  // namespace nasgrasp
