#pragma once
// Sweeps: one experiment run at several values of one of its fields, named by its path in the
// field table (`trial.force_limit_n`, `camera.position`, `objects[*].scale`, `objects[0].mass_kg`).
// The experiment file says
//
//   sweep: {field: trial.force_limit_n, values: [10, 20, 40]}     # or range: [from, to, step]
//
// and each value gives the experiment with that field set, through the same field table as a file
// that set it by hand: an unknown field or a value out of its range gets the table's own error.
// The poses and the trial seeds depend on the experiment's seed only, so every value runs the
// same trials.

#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment_file.h"

namespace nasgrasp {

struct Sweep {
  std::string field;                ///< the field's path
  std::vector<std::string> values;  ///< each as YAML text ("40", "[0.5, 0, 0.7]")
};

/// The sweep of the experiment file at `path`, or nothing when it has no `sweep:` block.
/// @throws std::runtime_error naming the file and `sweep.field`, `sweep.values` or `sweep.range`.
std::optional<Sweep> ReadSweep(const std::string& path);

/// The experiment of `path` with the sweep's field set to its value `k` (the `sweep:` block left
/// out). Its name stays the file's. @throws std::runtime_error naming the file, the value and
/// the field table's problems.
Experiment SweptExperiment(const std::string& path, const Sweep& sweep, std::size_t k);

}  // namespace nasgrasp
