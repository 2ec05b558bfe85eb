#pragma once
// Trial rows without their wall times: what two runs of one experiment must agree on whatever
// their workers, shards or checkouts.

#include <string>
#include <vector>

#include "runner/trials/trial_record.h"

namespace nasgrasp::testing {

inline std::vector<std::string> Outcomes(const std::vector<TrialRecord>& records) {
  std::vector<std::string> rows;
  for (auto r : records) {
    r.detect_s = r.trial_s = 0.0;
    rows.push_back(TrialCsvRow(r));
  }
  return rows;
}

}  // namespace nasgrasp::testing
