#pragma once
// Known-answer physics checks: scenarios whose outcome is known from first principles, run in the
// same simulation as the trials, so a change in a success rate can be told apart from a simulator
// artefact. Each row: the scenario, the analytic answer, the simulated one, the error and whether
// it is within the row's tolerance. `nasgrasp physics-check` prints them; tests run a subset.

#include <string>
#include <utility>
#include <vector>

namespace nasgrasp {

struct PhysicsCheckRow {
  std::string scenario;      ///< e.g. "friction law: box, 20 N"
  std::string quantity;      ///< what is compared, with its unit, e.g. "held mass [kg]"
  double analytic = 0.0;
  double simulated = 0.0;
  double error = 0.0;        ///< relative (|sim - analytic| / analytic) or absolute, see `relative`
  double tolerance = 0.0;
  bool relative = true;
  bool pass = false;
  std::string note;
};

struct PhysicsCheckConfig {
  /// What is gripped: the primitives and their mesh twins (MeshTwinOfPrimitive).
  std::vector<std::string> shapes{"box", "cylinder", "sphere", "box mesh", "cylinder mesh", "sphere mesh"};
  std::vector<double> forces_n{10.0, 20.0, 40.0};                 ///< grip force per pad [N]
  /// (mass [kg], force per pad [N]) of the light-object rows: F / m up to 8,000 m/s^2.
  std::vector<std::pair<double, double>> light_grips{{0.01, 40.0}, {0.01, 80.0}, {0.005, 40.0}};
  int bisection_steps = 7;       ///< the held-mass threshold to 3 / 2^steps of its analytic value
  double tolerance = 0.15;       ///< the friction law's relative tolerance
  double lift_speed_mps = 0.05;  ///< slow, so the lift adds little inertial load (m a << m g)
  bool contact_heights = true;   ///< the catalogue's rigid objects and the primitives at rest
  bool rolling = true;           ///< rest and rolling rows
  double roll_speed_mps = 0.2;   ///< the rolling rows' release speed
  std::vector<double> torsion_forces_n{20.0, 40.0};  ///< grip forces of the torsion rows (none: no rows)
  double bar_length_m = 0.20;    ///< the torsion bar (3 x 3 cm section)
  double bar_offset_m = 0.05;    ///< how far from its centre of mass it is gripped
  /// Plates pressed on the sponge for the stiffness row (none: no row) [kg]; strain stays < 10 %.
  std::vector<double> squeeze_plate_masses_kg{0.1, 0.3, 0.6};
};

/// Friction law of a parallel grip: held iff m g < 2 mu F, mu the combined (product) friction of
/// pad and object. Bisection on the object's mass; one row per shape and force.
std::vector<PhysicsCheckRow> FrictionLawRows(const PhysicsCheckConfig& config);

/// The friction law's other side: a light object squeezed hard is held, since m g << 2 mu F.
/// One row per primitive and light_grips pair: of three grips at yaws it looks the same at, with
/// the experiments' sequence (20 cm lift, 1 s hold), how many hold; analytic 3, tolerance 0.
/// A solver that stops short of convergence squeezes such an object out (docs/physics.md,
/// setting 13).
std::vector<PhysicsCheckRow> LightObjectRows(const PhysicsCheckConfig& config);

/// Every catalogue rigid object and primitive dropped from 5 mm: its lowest point at rest above
/// the table [mm]; analytic 0, tolerance 0.3 mm.
std::vector<PhysicsCheckRow> ContactHeightRows();

/// A 6 cm sphere (primitive and mesh) and a 6 x 10 cm cylinder lying on its side: released at
/// rest, the time until they are still (analytic 0, tolerance 1.5 s); released rolling at
/// `roll_speed_mps`, the distance until they stop against the analytic one for the configured
/// rolling resistance.
std::vector<PhysicsCheckRow> RestAndRollingRows(const PhysicsCheckConfig& config);

/// Torsional hold: a 20 cm bar gripped 5 cm off its centre of mass, lifted: the largest mass it
/// stays held at with less than 5 degrees of turn (bisection), against the estimate
/// m = 2 mu F r_mean / (g d) for a uniformly pressed 22 x 15 mm pad patch. One-sided.
std::vector<PhysicsCheckRow> TorsionRows(const PhysicsCheckConfig& config);

/// Squeeze stiffness: the catalogue sponge (its E and size) under rigid plates covering its top:
/// the force-compression slope against E A / L, tolerance 25 %.
std::vector<PhysicsCheckRow> SqueezeStiffnessRows(const PhysicsCheckConfig& config);

/// All rows the config asks for.
std::vector<PhysicsCheckRow> RunPhysicsChecks(const PhysicsCheckConfig& config);

/// A table a person can read: scenario, analytic, simulated, error, pass.
std::string FormatPhysicsTable(const std::vector<PhysicsCheckRow>& rows);

}  // namespace nasgrasp
