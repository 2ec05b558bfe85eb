#pragma once
// `check SWEEP --baseline BASELINE_SWEEP`: a sweep's run folder against a baseline sweep, value by
// value. The baseline is a sweep folder (sweep.json and values/NN/summary.json, as a sweep run
// writes them and results/drift/ ships them) of the same field and values.

#include <string>

#include "runner/runs/report.h"

namespace nasgrasp {

/// Whether `dir` is a sweep's run folder (it holds sweep.json).
bool IsSweepFolder(const std::string& dir);

/// Checks every value's run in `dir` against the same value's summary in `baseline_dir`
/// (CheckAgainstBaseline), each at alpha / (number of values): Bonferroni over the values.
/// Regressed when any value is. A value whose experiment or detectors differ from the
/// baseline's is refused unless `allow_different`, when the differences are printed.
/// @throws std::invalid_argument naming the field or values when the baseline is another sweep,
/// or a value's differences; std::runtime_error naming a missing or malformed file.
CheckResult CheckSweepAgainstBaseline(const std::string& dir, const std::string& baseline_dir, double alpha,
                                      bool allow_different);

}  // namespace nasgrasp
