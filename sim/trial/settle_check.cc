#include "sim/trial/settle_check.h"

#include <cmath>
#include <stdexcept>
#include <limits>
#include <vector>

namespace nasgrasp {
namespace {

constexpr double kSpeedWindow_s = 0.1;

// The centre's speed as its displacement over the last kSpeedWindow_s (`window` steps), which the
// solver's contact corrections do not inflate; over the whole history while it is shorter.
double WindowSpeed(const std::vector<Eigen::Vector3d>& history, int window) {
  const std::size_t back = history.size() > static_cast<std::size_t>(window) ? history.size() - 1 - window : 0;
  return (history.back() - history[back]).norm() / kSpeedWindow_s;
}

}  // namespace

double LowestPoint(const ObjectSpec& object, const Eigen::Isometry3d& X_WO) {
  double lowest = std::numeric_limits<double>::infinity();
  if (object.rigid) {
    for (const auto& part : object.rigid->parts) {
      for (const auto& v : part->vertices) lowest = std::min(lowest, (X_WO * v.cast<double>()).z());
    }
  } else if (object.primitive) {
    // O stands on the table under the primitive's centre: sample the shape's surface.
    const auto& p = *object.primitive;
    const Eigen::Vector3d half = 0.5 * p.size_m;
    const Eigen::Vector3d centre = X_WO * Eigen::Vector3d(0, 0, half.z());
    if (p.shape == PrimitiveObjectSpec::Shape::kSphere) return centre.z() - half.x();
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                   i & 4 ? half.z() : -half.z());
      lowest = std::min(lowest, (X_WO * (Eigen::Vector3d(0, 0, half.z()) + corner)).z());
    }
  }
  return lowest;
}

SettleReport CheckSettling(const ObjectSpec& object, double drop_height_m, double duration_s,
                           double rest_speed_mps, double max_sink_m) {
  World world(WorldConfigFor(object, WorldConfig{}));
  PlacedObject placed = PlaceObject(&world, object, 0.5, 0.0, 0.3);
  const BodyId id = placed.body_ids.front();
  if (object.soft) {
    world.TranslateSoftBody(id, Eigen::Vector3d(0, 0, drop_height_m));
  } else {
    Eigen::Isometry3d X = world.RigidBodyPose(id);
    X.translation().z() += drop_height_m;
    world.SetRigidBodyPose(id, X);
  }
  // A soft body's lowest point is its lowest node; O of a rigid one carries its geometry.
  auto lowest = [&]() {
    if (!object.soft) return LowestPoint(object, placed.X_WO());
    Eigen::Vector3d lo, hi;
    world.SoftBodyBounds(id, &lo, &hi);
    return lo.z() - object.soft->margin_m;
  };
  SettleReport report;
  const int steps = static_cast<int>(std::ceil(duration_s / world.time_step_s()));
  const int window = static_cast<int>(std::ceil(kSpeedWindow_s / world.time_step_s()));
  std::vector<Eigen::Vector3d> history;
  for (int k = 0; k < steps; ++k) {
    if (auto problem = world.Step()) {
      report.problem = "unstable: " + *problem;
      return report;
    }
    history.push_back(placed.target.p_WO());
    const double speed = WindowSpeed(history, window);
    if (speed < rest_speed_mps) {
      if (report.settle_time_s < 0) report.settle_time_s = world.time_s();
    } else {
      report.settle_time_s = -1.0;
    }
    report.sink_m = -lowest();
    report.max_sink_m = std::max(report.max_sink_m, report.sink_m);
    report.final_speed_mps = speed;
  }
  if (report.settle_time_s < 0) {
    report.problem = "still moving after " + std::to_string(duration_s) + " s (" +
                     std::to_string(report.final_speed_mps) + " m/s)";
  } else if (report.sink_m > max_sink_m) {
    report.problem = "sank " + std::to_string(report.sink_m * 1000) + " mm into the table";
  }
  report.settled = report.problem.empty();
  return report;
}

RollReport RollOnTable(const ObjectSpec& object, double speed_mps, double radius_m, double duration_s,
                       double rest_speed_mps, const WorldConfig& world_config) {
  if (object.soft) throw std::invalid_argument("RollOnTable: " + object.name + " is a soft body");
  World world(WorldConfigFor(object, world_config));
  PlacedObject placed = PlaceObject(&world, object, 0.3, 0.0, 0.0);
  const BodyId id = placed.body_ids.front();
  world.SetRigidBodyVelocity(id, Eigen::Vector3d(speed_mps, 0, 0),
                             Eigen::Vector3d(0, speed_mps / radius_m, 0));
  const Eigen::Vector3d start = placed.target.p_WO();
  const int steps = static_cast<int>(std::ceil(duration_s / world.time_step_s()));
  const int window = static_cast<int>(std::ceil(kSpeedWindow_s / world.time_step_s()));
  std::vector<Eigen::Vector3d> history{start};
  RollReport report;
  for (int k = 0; k < steps; ++k) {
    if (auto problem = world.Step()) {
      report.problem = "unstable: " + *problem;
      return report;
    }
    history.push_back(placed.target.p_WO());
    const double speed = WindowSpeed(history, window);
    if (speed >= rest_speed_mps || history.size() <= static_cast<std::size_t>(window)) {
      report.rest_time_s = -1.0;
    } else if (report.rest_time_s < 0) {
      report.rest_time_s = world.time_s() - kSpeedWindow_s;  // the window's start: when it stopped
    }
  }
  report.distance_m = (history.back() - start).head<2>().norm();
  if (report.rest_time_s < 0) report.problem = "still moving after " + std::to_string(duration_s) + " s";
  return report;
}

}  // namespace nasgrasp
