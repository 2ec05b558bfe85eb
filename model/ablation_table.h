#pragma once
// Swap-one-cell ablations from a proxy study (model/proxy_study.h) whose given genomes are the
// reference genome with a cell swapped: each variant against the reference genome at the
// reference budget, paired by seed (a seed gives every architecture the same shuffles and
// views), with a paired t-test and Holm's correction over the variants.

#include <string>
#include <vector>

#include "model/proxy_study.h"

namespace nasgrasp {

struct AblationRow {
  std::string genome;
  int pairs = 0;                        ///< seeds both trained at
  double mean = 0.0, std = 0.0;         ///< the variant's accuracy over those seeds
  double reference_mean = 0.0, reference_std = 0.0;
  double difference = 0.0;              ///< mean of variant - reference, per seed
  double t = 0.0, p = 1.0, p_holm = 1.0;  ///< two-sided; 1 with fewer than 2 pairs
};

/// One row for each of architectures 1..given, in order.
std::vector<AblationRow> Ablations(const std::vector<StudyRecord>& records, const std::string& reference, int given);

/// ablations.md and ablations.csv in `dir` (nothing when `given` is 0).
void WriteAblations(const std::string& dir, const std::vector<StudyRecord>& records, const std::string& reference,
                    int given);

}  // namespace nasgrasp
