#include "sim/trial/clutter_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "common/text_format.h"

namespace nasgrasp {
namespace {

// A uniformly random rotation (Shoemake 1992, from three uniform numbers).
Eigen::Matrix3d RandomRotation(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(*rng), u2 = unit(*rng), u3 = unit(*rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(2 * M_PI * u3), a * std::sin(2 * M_PI * u2), a * std::cos(2 * M_PI * u2),
                             b * std::sin(2 * M_PI * u3));
  return q.normalized().toRotationMatrix();
}

// The object's footprint in O: the x-y bounds of its parts' vertices.
struct Footprint {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
};

Footprint FootprintOf(const ObjectSpec& spec) {
  Footprint f;
  f.lo.setConstant(std::numeric_limits<double>::infinity());
  f.hi.setConstant(-std::numeric_limits<double>::infinity());
  for (const auto& part : spec.rigid->parts) {
    for (const auto& v : part->vertices) {
      const Eigen::Vector2d p(v.x(), v.y());
      f.lo = f.lo.cwiseMin(p);
      f.hi = f.hi.cwiseMax(p);
    }
  }
  return f;
}

// The footprint's corners in W with O at (x, y) turned by yaw.
std::array<Eigen::Vector2d, 4> Corners(const Footprint& f, double x, double y, double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  const Eigen::Vector2d o(x, y);
  return {o + R * f.lo, o + R * Eigen::Vector2d(f.hi.x(), f.lo.y()), o + R * f.hi,
          o + R * Eigen::Vector2d(f.lo.x(), f.hi.y())};
}

// Whether two convex quadrilaterals lie further apart than `gap` along some edge normal
// (the separating-axis test, each side grown by gap / 2).
bool Separated(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b, double gap) {
  for (const auto* shape : {&a, &b}) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d edge = (*shape)[k + 1] - (*shape)[k];
      const Eigen::Vector2d n = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
      double a_lo = 1e9, a_hi = -1e9, b_lo = 1e9, b_hi = -1e9;
      for (const auto& p : a) a_lo = std::min(a_lo, n.dot(p)), a_hi = std::max(a_hi, n.dot(p));
      for (const auto& p : b) b_lo = std::min(b_lo, n.dot(p)), b_hi = std::max(b_hi, n.dot(p));
      if (a_hi + gap <= b_lo || b_hi + gap <= a_lo) return true;
    }
  }
  return false;
}

bool CornersInWorkspace(const ClutterSceneConfig& config, const std::array<Eigen::Vector2d, 4>& corners) {
  for (const auto& c : corners) {
    if (!InWorkspace(config, Eigen::Vector3d(c.x(), c.y(), 0.0))) return false;
  }
  return true;
}

// The object added with its rigid body at X_WB, at rest.
PlacedObject PlaceAt(World* world, const ObjectSpec& spec, const Eigen::Isometry3d& X_WB) {
  PlacedObject placed = PlaceObject(world, spec, X_WB.translation().x(), X_WB.translation().y(), 0.0);
  const BodyId id = placed.body_ids.front();
  world->SetRigidBodyPose(id, X_WB);
  world->SetRigidBodyVelocity(id, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  return placed;
}

// Steps until every body rests for trial.rest_steps steps in a row, at most `seconds`;
// `each_step` runs before every step (the robot's arm held at home). A physics problem, if any.
std::optional<std::string> Settle(World* world, const std::vector<BodyId>& bodies, const TrialConfig& trial,
                                  double seconds, const std::function<void()>& each_step) {
  const int steps = static_cast<int>(std::ceil(seconds / world->time_step_s()));
  for (int k = 0, resting = 0; k < steps && resting < trial.rest_steps; ++k) {
    if (each_step) each_step();
    if (auto problem = world->Step()) return problem;
    bool at_rest = true;
    for (const BodyId id : bodies) at_rest = at_rest && world->RigidBodyLinearVelocity(id).norm() < trial.sleep_below_mps;
    resting = at_rest ? resting + 1 : 0;
  }
  return std::nullopt;
}

// The objects whose bodies are still in the workspace and on the table, at their poses now.
std::vector<ClutterObject> InWorkspaceNow(const ClutterSceneConfig& config, const World& world,
                                          const std::vector<ClutterObject>& objects, const std::vector<BodyId>& bodies) {
  std::vector<ClutterObject> kept;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Isometry3d X_WB = world.RigidBodyPose(bodies[i]);
    if (InWorkspace(config, X_WB.translation()) && X_WB.translation().z() > 0.0) {
      kept.push_back({objects[i].item, X_WB});
    }
  }
  return kept;
}

void AddBoxWalls(World* world, const ClutterSceneConfig& config) {
  const double t = 0.02, s = 0.5 * config.workspace_m, h = config.box_height_m;
  ContactMaterial material;
  material.friction = 0.3;
  for (int side = 0; side < 4; ++side) {
    ShapeDesc wall;
    wall.kind = ShapeDesc::Kind::kBox;
    const bool along_x = side < 2;
    wall.box_size = along_x ? Eigen::Vector3d(config.workspace_m + 2 * t, t, h) : Eigen::Vector3d(t, config.workspace_m, h);
    Eigen::Isometry3d X_WW = Eigen::Isometry3d::Identity();
    const double offset = (side % 2 == 0 ? 1.0 : -1.0) * (s + 0.5 * t);
    X_WW.translation() = Eigen::Vector3d(config.centre.x() + (along_x ? 0.0 : offset),
                                         config.centre.y() + (along_x ? offset : 0.0), 0.5 * h);
    world->AddRigidBody("box wall", {wall}, 0.0, X_WW, material);
  }
}

// Drops the objects one by one into the box; their poses once all have settled in it.
std::vector<ClutterObject> DropIntoBox(const ClutterSceneConfig& config, const TrialConfig& trial,
                                       const std::vector<ObjectSpec>& specs, std::mt19937_64* rng,
                                       std::optional<std::string>* problem) {
  World world(trial.world);
  AddBoxWalls(&world, config);
  const double inner = std::max(0.0, 0.5 * config.workspace_m - 0.05);
  std::uniform_real_distribution<double> along(-inner, inner);
  std::vector<ClutterObject> objects;
  std::vector<BodyId> bodies;
  for (int k = 0; k < static_cast<int>(specs.size()); ++k) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    const double x = config.centre.x() + along(*rng), y = config.centre.y() + along(*rng);
    X_WB.linear() = RandomRotation(rng);
    X_WB.translation() = Eigen::Vector3d(x, y, config.drop_height_m);
    bodies.push_back(PlaceAt(&world, specs[k], X_WB).body_ids.front());
    objects.push_back({k, X_WB});
    *problem = Settle(&world, bodies, trial, config.drop_settle_s, {});
    if (*problem) return {};
  }
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i].X_WB = world.RigidBodyPose(bodies[i]);
  return objects;
}

// Upright objects at random poses where each touches nothing; the ones that found a place.
std::vector<ClutterObject> PlacePacked(const ClutterSceneConfig& config, const std::vector<ObjectSpec>& specs,
                                       std::mt19937_64* rng) {
  const double s = 0.5 * config.workspace_m;
  std::uniform_real_distribution<double> along(-s, s), turn(-M_PI, M_PI);
  std::vector<std::array<Eigen::Vector2d, 4>> taken;
  std::vector<ClutterObject> objects;
  World scratch(WorldConfig{});  // only to read each object's body pose at a placement
  for (int k = 0; k < static_cast<int>(specs.size()); ++k) {
    const Footprint f = FootprintOf(specs[k]);
    for (int attempt = 0; attempt < config.packed_tries; ++attempt) {
      const double x = config.centre.x() + along(*rng), y = config.centre.y() + along(*rng), yaw = turn(*rng);
      const auto corners = Corners(f, x, y, yaw);
      if (!CornersInWorkspace(config, corners)) continue;
      bool free = true;
      for (const auto& other : taken) free = free && Separated(corners, other, config.packed_gap_m);
      if (!free) continue;
      taken.push_back(corners);
      const PlacedObject placed = PlaceObject(&scratch, specs[k], x, y, yaw);
      objects.push_back({k, scratch.RigidBodyPose(placed.body_ids.front())});
      break;
    }
  }
  return objects;
}

}  // namespace

bool InWorkspace(const ClutterSceneConfig& config, const Eigen::Vector3d& p_W) {
  const double s = 0.5 * config.workspace_m;
  return std::abs(p_W.x() - config.centre.x()) <= s && std::abs(p_W.y() - config.centre.y()) <= s;
}

ClutterDraw DrawClutterObjects(const ClutterSceneConfig& config, int count, std::uint64_t seed) {
  if (count < 1) throw std::invalid_argument("clutter: the object set is empty");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> member(0, count - 1);
  std::uniform_real_distribution<double> factor(config.scale[0], config.scale[1]);
  ClutterDraw draw;
  for (int k = 0; k < config.objects; ++k) {
    draw.members.push_back(member(rng));
    draw.scales.push_back(factor(rng));
  }
  return draw;
}

std::vector<ClutterObject> SetUpClutter(const ClutterSceneConfig& config, const TrialConfig& trial,
                                        const std::vector<ObjectSpec>& specs, std::uint64_t seed,
                                        std::optional<std::string>* problem) {
  for (const auto& spec : specs) {
    if (!spec.rigid) throw std::invalid_argument("clutter: object '" + spec.name + "' is not a rigid mesh object");
  }
  if (config.kind != "pile" && config.kind != "packed") {
    throw std::invalid_argument("clutter: unknown scenario '" + config.kind + "' (valid: pile, packed)");
  }
  std::mt19937_64 rng(seed);
  std::vector<ClutterObject> objects =
      config.kind == "pile" ? DropIntoBox(config, trial, specs, &rng, problem) : PlacePacked(config, specs, &rng);
  if (*problem) return {};
  // Without the box (or after placing): everything settles, and what left the workspace goes.
  return SettleAndKeep(config, trial, specs, objects, config.settle_s, problem);
}

std::vector<ClutterObject> SettleAndKeep(const ClutterSceneConfig& config, const TrialConfig& trial,
                                         const std::vector<ObjectSpec>& specs, const std::vector<ClutterObject>& objects,
                                         double settle_s, std::optional<std::string>* problem) {
  World world(trial.world);
  std::vector<BodyId> bodies;
  for (const auto& o : objects) bodies.push_back(PlaceAt(&world, specs[o.item], o.X_WB).body_ids.front());
  *problem = Settle(&world, bodies, trial, settle_s, {});
  if (*problem) return {};
  return InWorkspaceNow(config, world, objects, bodies);
}

ClutterScene BuildClutterScene(const TrialConfig& trial, const std::vector<ObjectSpec>& specs,
                               const std::vector<ClutterObject>& objects, double settle_s) {
  ClutterScene scene;
  scene.world = std::make_unique<World>(trial.world);
  World* world = scene.world.get();
  scene.robot = std::make_unique<Robot>(world, trial.robot, JointVector::Zero());
  const JointVector q_home = MoveToHome(scene.robot.get(), trial.sequence);
  std::vector<BodyId> bodies;
  for (const auto& o : objects) {
    scene.placed.push_back(PlaceAt(world, specs[o.item], o.X_WB));
    bodies.push_back(scene.placed.back().body_ids.front());
  }
  Robot* robot = scene.robot.get();
  scene.problem = Settle(world, bodies, trial, settle_s, [&] { robot->CommandArm(q_home, JointVector::Zero()); });
  scene.objects = objects;
  if (scene.problem) return scene;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    scene.objects[i].X_WB = world->RigidBodyPose(bodies[i]);
    if (world->RigidBodyLinearVelocity(bodies[i]).norm() < trial.sleep_below_mps) world->PutToSleep(bodies[i]);
  }
  return scene;
}

ClutterAttemptResult GraspInClutter(const ClutterSceneConfig& config, const TrialConfig& trial,
                                    const std::vector<ObjectSpec>& specs, ClutterScene* scene,
                                    const GraspCommand& command) {
  World* world = scene->world.get();
  const std::size_t n = scene->placed.size();
  std::vector<double> z_rest;
  GraspTarget target;
  for (const auto& placed : scene->placed) {
    target.bodies.push_back(placed.body_ids.front());
    z_rest.push_back(world->RigidBodyPose(placed.body_ids.front()).translation().z());
  }
  // The sequence judges the rise of its target: here the highest rise of any object, so that a
  // grasp holds whichever object it picked up.
  const std::vector<BodyId> bodies = target.bodies;
  target.p_WO = [world, bodies, z_rest]() -> Eigen::Vector3d {
    double rise = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      rise = std::max(rise, world->RigidBodyPose(bodies[i]).translation().z() - z_rest[i]);
    }
    return Eigen::Vector3d(0.0, 0.0, rise);
  };
  ClutterAttemptResult result;
  result.trial.command = command;
  result.trial.grasp = ExecuteGrasp(world, scene->robot.get(), target, command, trial.sequence);
  if (result.trial.grasp.reason == FailureReason::kUnstable) return result;
  const double held = trial.sequence.success_lift_fraction * trial.sequence.lift_height_m;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = world->RigidBodyPose(bodies[i]).translation();
    if (p.z() - z_rest[i] > held) result.lifted.push_back(static_cast<int>(i));
    const double d = (p - command.p_WT).head<2>().norm();
    if (d < nearest) nearest = d, result.grasped = static_cast<int>(i);
  }
  if (!result.lifted.empty()) result.grasped = result.lifted.front();
  if (result.trial.grasp.success && result.lifted.size() > 1) {
    result.trial.grasp.success = false;
    result.trial.grasp.reason = FailureReason::kDoubleLift;
    result.trial.grasp.detail = "lifted " + std::to_string(result.lifted.size()) + " objects at once";
  }
  std::vector<ClutterObject> rest;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::find(result.lifted.begin(), result.lifted.end(), static_cast<int>(i)) != result.lifted.end()) continue;
    rest.push_back({scene->objects[i].item, world->RigidBodyPose(bodies[i])});
  }
  // What the attempt disturbed settles; what left the workspace (or the table) goes.
  std::optional<std::string> problem;
  result.left = SettleAndKeep(config, trial, specs, rest, config.after_grasp_settle_s, &problem);
  result.pushed_out = static_cast<int>(rest.size() - result.left.size());
  if (problem) {
    result.trial.grasp.success = false;
    result.trial.grasp.reason = FailureReason::kUnstable;
    result.trial.grasp.detail = "simulation unstable while the objects settled after the grasp: " + *problem;
  }
  return result;
}

}  // namespace nasgrasp
