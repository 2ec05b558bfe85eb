#include "runner/physics_check/physics_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "objects/catalogue.h"
#include "sim/trial/settle_check.h"
#include "sim/trial/squeeze_check.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp {
namespace {

constexpr double kGravity = 9.81;
// The TCP this far below a tall object's top: the palm sits 40 mm above the TCP (gripper URDF).
constexpr double kPalmClearance_m = 0.03;

PhysicsCheckRow Row(std::string scenario, std::string quantity, double analytic, double simulated, double tolerance,
                    bool relative) {
  PhysicsCheckRow row;
  row.scenario = std::move(scenario);
  row.quantity = std::move(quantity);
  row.analytic = analytic;
  row.simulated = simulated;
  row.relative = relative;
  row.tolerance = tolerance;
  row.error = relative ? std::abs(simulated - analytic) / std::max(1e-12, std::abs(analytic))
                       : std::abs(simulated - analytic);
  row.pass = std::isfinite(simulated) && row.error <= tolerance;
  return row;
}

// The mass at which `holds` turns false, by bisection between lo_factor and hi_factor times the
// analytic one (`steps` halvings); NaN with `note` set when it does not turn inside that bracket.
double BisectMass(const std::function<bool(double)>& holds, double analytic, double lo_factor, double hi_factor,
                  int steps, std::string* note) {
  double lo = lo_factor * analytic, hi = hi_factor * analytic;
  char text[96];
  if (!holds(lo)) {
    std::snprintf(text, sizeof(text), "fails even at %.0f %% of the analytic mass", 100 * lo_factor);
    *note = text;
    return NAN;
  }
  if (holds(hi)) {
    std::snprintf(text, sizeof(text), "still holds at %.0fx the analytic mass", hi_factor);
    *note = text;
    return NAN;
  }
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// "box", "cylinder", "sphere" or one of them followed by " mesh" (its mesh twin).
struct CheckObject {
  ObjectSpec spec;
  PrimitiveObjectSpec primitive;  ///< the size, mass and friction either way
};

CheckObject MakeCheckObject(const std::string& name) {
  const bool mesh = name.size() > 5 && name.compare(name.size() - 5, 5, " mesh") == 0;
  const std::string shape = mesh ? name.substr(0, name.size() - 5) : name;
  CheckObject object;
  object.primitive = DefaultPrimitive(shape);
  if (mesh) {
    object.spec = MeshTwinOfPrimitive(shape);
  } else {
    object.spec.name = shape;
    object.spec.category = "primitive";
    object.spec.primitive = object.primitive;
  }
  return object;
}

// The friction between the pads and an object: Bullet combines the two coefficients as their product.
double GripFriction(double object_friction) { return GripperConfig{}.pad_friction * object_friction; }

void SetMass(ObjectSpec* spec, double mass_kg) {
  if (spec->primitive) spec->primitive->mass_kg = mass_kg;
  if (spec->rigid) spec->rigid->mass_kg = mass_kg;
}

// The object held at its centre (see kPalmClearance_m), closing along X of W, gripped at
// `force_n` per pad and lifted slowly: whether it is still held after the hold. A grip near its
// limit can go either way on a change of 1e-7 kg (measured: the 6 cm sphere at 40 N), so the
// object is tried at three yaws it looks the same at (0, pi/2, pi for the cube, the upright
// cylinder and the sphere) and counts as held when at least two hold.
int HeldCount(const TrialConfig& trial, CheckObject object, double mass_kg) {
  SetMass(&object.spec, mass_kg);
  const double centre = RestHeight(object.primitive);
  int held = 0;
  for (const double yaw : {0.0, M_PI / 2, M_PI}) {
    ObjectPlacement placement;
    placement.yaw = yaw;
    GraspCommand command;
    // At the centre, but high enough that the palm (40 mm above the TCP) clears a tall object's top.
    command.p_WT = Eigen::Vector3d(placement.x, placement.y, std::max(centre, 2.0 * centre - kPalmClearance_m));
    command.yaw = 0.0;
    held += RunTrial(trial, object.spec, placement, command).grasp.success;
  }
  return held;
}

bool Held(const PhysicsCheckConfig& config, const CheckObject& object, double mass_kg, double force_n) {
  TrialConfig trial;
  trial.robot.gripper.force_limit_n = force_n;
  trial.sequence.lift_speed_mps = config.lift_speed_mps;
  trial.sequence.lift_height_m = 0.05;
  return HeldCount(trial, object, mass_kg) >= 2;
}

}  // namespace

std::vector<PhysicsCheckRow> FrictionLawRows(const PhysicsCheckConfig& config) {
  std::vector<PhysicsCheckRow> rows;
  for (const auto& shape : config.shapes) {
    const CheckObject object = MakeCheckObject(shape);
    const double mu = GripFriction(object.primitive.friction);
    for (const double force : config.forces_n) {
      const double analytic = 2.0 * mu * force / kGravity;
      std::string note;
      const double simulated = BisectMass([&](double m) { return Held(config, object, m, force); }, analytic, 0.02,
                                          3.0, config.bisection_steps, &note);
      char scenario[96];
      std::snprintf(scenario, sizeof(scenario), "friction law: %s, %.0f N per pad, mu %.2f", shape.c_str(), force, mu);
      PhysicsCheckRow row = Row(scenario, "held mass [kg]", analytic, simulated, config.tolerance, true);
      row.note = note;
      rows.push_back(row);
    }
  }
  return rows;
}

std::vector<PhysicsCheckRow> LightObjectRows(const PhysicsCheckConfig& config) {
  std::vector<PhysicsCheckRow> rows;
  for (const char* shape : {"box", "cylinder", "sphere"}) {
    const CheckObject object = MakeCheckObject(shape);
    for (const auto& [mass, force] : config.light_grips) {
      TrialConfig trial;  // the experiments' lift and hold
      trial.robot.gripper.force_limit_n = force;
      char scenario[96];
      std::snprintf(scenario, sizeof(scenario), "light object: %s, %.0f g, %.0f N per pad", shape, 1000 * mass, force);
      PhysicsCheckRow row = Row(scenario, "grips held (of 3)", 3.0, HeldCount(trial, object, mass), 0.0, false);
      char law[64];
      const double mu = GripFriction(object.primitive.friction);
      std::snprintf(law, sizeof(law), "m g is %.2f %% of 2 mu F", 100.0 * mass * kGravity / (2.0 * mu * force));
      row.note = law;
      rows.push_back(row);
    }
  }
  return rows;
}

std::vector<PhysicsCheckRow> ContactHeightRows() {
  std::vector<PhysicsCheckRow> rows;
  auto add = [&](const std::string& label, const ObjectSpec& spec) {
    const SettleReport report = CheckSettling(spec, 0.005, 1.5);
    PhysicsCheckRow row = Row("contact height: " + label, "lowest point above the table [mm]", 0.0,
                              -1000.0 * report.sink_m, 0.3, false);
    if (!report.problem.empty()) row.note = report.problem;
    rows.push_back(row);
  };
  for (const char* primitive : {"box", "cylinder", "sphere"}) {
    add(primitive, ResolveObject(primitive, 0, 0));
    add(std::string(primitive) + " mesh", MeshTwinOfPrimitive(primitive));
  }
  const Catalogue& catalogue = Catalogue::Default();
  for (const auto& entry : catalogue.entries()) {
    if (!entry.soft) add(entry.name, catalogue.Spec(entry));
  }
  return rows;
}

namespace {

// The cylinder's mesh twin lying on its side (axis along Y of O), standing on z = 0.
ObjectSpec LyingCylinder() {
  ObjectSpec spec = MeshTwinOfPrimitive("cylinder");
  const PrimitiveObjectSpec primitive = DefaultPrimitive("cylinder");
  auto mesh = std::make_shared<TriangleMesh>(*spec.rigid->parts.front());
  const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()).toRotationMatrix();
  for (auto& v : mesh->vertices) {
    v = R * (v - Eigen::Vector3f(0, 0, static_cast<float>(RestHeight(primitive))));
    v.z() += static_cast<float>(0.5 * primitive.size_m.x());
  }
  spec.rigid->parts = {mesh};
  spec.name = spec.rigid->name = "cylinder lying on its side";
  return spec;
}

}  // namespace

std::vector<PhysicsCheckRow> RestAndRollingRows(const PhysicsCheckConfig& config) {
  struct Case {
    std::string label;
    ObjectSpec spec;
    double radius_m, rolling_friction_m, inertia_ratio;  // I / (m r^2) about the rolling axis
  };
  const PrimitiveObjectSpec sphere = DefaultPrimitive("sphere"), cylinder = DefaultPrimitive("cylinder");
  std::vector<Case> cases = {
      {"sphere", ResolveObject("sphere", 0, 0), 0.5 * sphere.size_m.x(), sphere.rolling_friction, 0.4},
      {"sphere mesh", MeshTwinOfPrimitive("sphere"), 0.5 * sphere.size_m.x(), sphere.rolling_friction, 0.4},
      {"cylinder on its side", LyingCylinder(), 0.5 * cylinder.size_m.x(), cylinder.rolling_friction, 0.5}};
  const double table_friction = WorldConfig{}.table_friction;
  std::vector<PhysicsCheckRow> rows;
  for (const auto& c : cases) {
    const RollReport still = RollOnTable(c.spec, 0.0, c.radius_m, 2.0);
    PhysicsCheckRow rest = Row("rest: " + c.label + " released at rest", "time to rest [s]", 0.0,
                               still.rest_time_s < 0 ? NAN : still.rest_time_s, 1.5, false);
    rest.note = still.problem;
    rows.push_back(rest);
    // Rolling resistance: a torque b N against the rolling (Bullet combines the lever as
    // b = object rolling friction x table friction + table rolling friction (0) x object friction),
    // so the centre decelerates at (b g / r) / (1 + I / (m r^2)) and stops after v^2 / (2 a).
    const double b = c.rolling_friction_m * table_friction;
    const double deceleration = b * kGravity / c.radius_m / (1.0 + c.inertia_ratio);
    const double v = config.roll_speed_mps;
    const RollReport rolled = RollOnTable(c.spec, v, c.radius_m, 2.0 + 2.0 * v / deceleration);
    char scenario[96];
    std::snprintf(scenario, sizeof(scenario), "rolling: %s from %.1f m/s, b %.2f mm", c.label.c_str(), v, 1000 * b);
    PhysicsCheckRow roll = Row(scenario, "distance to rest [m]", v * v / (2.0 * deceleration),
                               rolled.rest_time_s < 0 ? NAN : rolled.distance_m, config.tolerance, true);
    roll.note = rolled.problem;
    rows.push_back(roll);
  }
  return rows;
}

namespace {

// Mean distance from the centre of a uniformly pressed a x b rectangle [m] (midpoint sum).
double MeanPatchRadius(double a, double b) {
  constexpr int n = 200;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) sum += std::hypot(a * ((i + 0.5) / n - 0.5), b * ((j + 0.5) / n - 0.5));
  }
  return sum / (n * n);
}

// The 20 cm bar gripped 5 cm off its centre of mass (see TorsionRows): whether it is still held
// and has turned less than 5 degrees, at two of three grips mirrored about the bar's centre line.
bool HeldUpright(const PhysicsCheckConfig& config, double mass_kg, double force_n) {
  PrimitiveObjectSpec bar = DefaultPrimitive("box");
  bar.size_m = Eigen::Vector3d(config.bar_length_m, 0.03, 0.03);
  bar.mass_kg = mass_kg;
  TrialConfig trial;
  trial.robot.gripper.force_limit_n = force_n;
  trial.sequence.lift_speed_mps = config.lift_speed_mps;
  trial.sequence.lift_height_m = 0.05;
  int held = 0;
  for (const double yaw : {0.0, M_PI, 2 * M_PI}) {
    ObjectPlacement placement;
    placement.yaw = yaw;
    GraspCommand command;  // across the bar, its pads over the bar's upper half
    command.p_WT = Eigen::Vector3d(placement.x + config.bar_offset_m, placement.y, bar.size_m.z());
    command.yaw = M_PI / 2;
    const TrialResult r = RunPrimitiveTrial(trial, bar, placement, command);
    held += r.grasp.success && r.object_tilt_final_rad < 5.0 * M_PI / 180.0;
  }
  return held >= 2;
}

}  // namespace

std::vector<PhysicsCheckRow> TorsionRows(const PhysicsCheckConfig& config) {
  // The pads (22 mm wide) overlap the 3 cm bar's upper 15 mm (the TCP at its top, the fingertips
  // 15 mm below): a 22 x 15 mm patch per pad under uniform pressure resists turning about the
  // closing axis with at most mu F r_mean; the bar's weight turns it with m g d.
  const GripperConfig gripper;
  const double mu = GripFriction(DefaultPrimitive("box").friction);
  const double r_mean = MeanPatchRadius(gripper.pad_width_m, 0.015);
  std::vector<PhysicsCheckRow> rows;
  for (const double force : config.torsion_forces_n) {
    const double analytic = 2.0 * mu * force * r_mean / (kGravity * config.bar_offset_m);
    std::string note;
    const double simulated = BisectMass([&](double m) { return HeldUpright(config, m, force); }, analytic, 0.05, 6.0,
                                        config.bisection_steps, &note);
    char scenario[128];
    std::snprintf(scenario, sizeof(scenario), "torsion: %.0f cm bar %.0f cm off centre, %.0f N, patch r %.1f mm",
                  100 * config.bar_length_m, 100 * config.bar_offset_m, force, 1000 * r_mean);
    // One-sided: the bar must not turn out of the grip at a load the patch estimate says it holds.
    PhysicsCheckRow row = Row(scenario, "upright up to mass [kg]", analytic, simulated, config.tolerance, true);
    row.pass = std::isfinite(simulated) && simulated >= (1.0 - config.tolerance) * analytic;
    char one_sided[64];
    std::snprintf(one_sided, sizeof(one_sided), "one-sided: simulated >= %.0f %% of the estimate",
                  100 * (1.0 - config.tolerance));
    row.note = note.empty() ? one_sided : note;
    rows.push_back(row);
  }
  return rows;
}

std::vector<PhysicsCheckRow> SqueezeStiffnessRows(const PhysicsCheckConfig& config) {
  const Catalogue& catalogue = Catalogue::Default();
  const ObjectSpec sponge = catalogue.Spec(*catalogue.Find("sponge"));
  const SoftObjectSpec& soft = *sponge.soft;
  const double area = soft.size_m.x() * soft.size_m.y(), height = soft.size_m.z();
  const double analytic = soft.youngs_modulus_pa * area / height;
  // Least-squares slope through the origin of force against compression.
  double f_d = 0.0, d_d = 0.0, worst_strain = 0.0;
  for (const double mass : config.squeeze_plate_masses_kg) {
    const double d = CompressionUnderPlate(sponge, mass);
    f_d += mass * kGravity * d;
    d_d += d * d;
    worst_strain = std::max(worst_strain, d / height);
  }
  char scenario[128];
  std::snprintf(scenario, sizeof(scenario), "squeeze: sponge under a plate, E %.0f kPa, strain <= %.1f %%",
                soft.youngs_modulus_pa / 1000, 100 * worst_strain);
  PhysicsCheckRow row = Row(scenario, "stiffness E A / L [N/m]", analytic, d_d > 0 ? f_d / d_d : NAN, 0.25, true);
  if (worst_strain > 0.1) row.note = "strain above 10 %: not the small-strain regime";
  return {row};
}

std::vector<PhysicsCheckRow> RunPhysicsChecks(const PhysicsCheckConfig& config) {
  std::vector<PhysicsCheckRow> rows = FrictionLawRows(config);
  for (auto& row : LightObjectRows(config)) rows.push_back(std::move(row));
  if (config.contact_heights) {
    for (auto& row : ContactHeightRows()) rows.push_back(std::move(row));
  }
  if (config.rolling) {
    for (auto& row : RestAndRollingRows(config)) rows.push_back(std::move(row));
  }
  for (auto& row : TorsionRows(config)) rows.push_back(std::move(row));
  if (!config.squeeze_plate_masses_kg.empty()) {
    for (auto& row : SqueezeStiffnessRows(config)) rows.push_back(std::move(row));
  }
  return rows;
}

std::string FormatPhysicsTable(const std::vector<PhysicsCheckRow>& rows) {
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof(line), "%-54s %-34s %10s %10s %12s  %s\n", "scenario", "quantity", "analytic",
                "simulated", "error", "pass");
  out << line;
  for (const auto& r : rows) {
    char error[32];
    if (r.relative) std::snprintf(error, sizeof(error), "%.1f%% (%.0f%%)", 100 * r.error, 100 * r.tolerance);
    else std::snprintf(error, sizeof(error), "%.3f (%.1f)", r.error, r.tolerance);
    std::snprintf(line, sizeof(line), "%-54s %-34s %10.4f %10.4f %12s  %s%s%s\n", r.scenario.c_str(),
                  r.quantity.c_str(), r.analytic, r.simulated, error, r.pass ? "yes" : "NO",
                  r.note.empty() ? "" : "  ", r.note.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace nasgrasp
