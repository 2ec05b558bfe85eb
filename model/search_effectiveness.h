#pragma once
// The search's "effectiveness probabilities" (paper table 2), and whether they mean anything:
// each cell's share at each position among the top K candidates of a stage, beside its share
// among all of them, with a one-sided exact test per cell and position and Holm's correction
// over all of them. Under the null that a cell does not change a candidate's rank, the top K is
// a random K of the N candidates, so the cell's count among them is hypergeometric; a share
// among the top that only repeats how often uniform sampling drew the cell is not effectiveness.

#include <map>
#include <string>
#include <vector>

#include "model/architecture_search.h"

namespace nasgrasp {

/// Effectiveness: for each position (0..7), each cell's share among `top`.
std::vector<std::map<std::string, double>> Effectiveness(const std::vector<Candidate>& top);

struct CellTest {
  int position = 0;          ///< 0..7
  std::string type, cell;    ///< normal, attention or reduction; the cell's name
  int top_count = 0, top_n = 0, all_count = 0, all_n = 0;
  double p = 1.0;            ///< P(top_count or more among the top | all_count among all)
  double p_holm = 1.0;       ///< adjusted over every cell and position tested
  double share_top() const { return top_n ? static_cast<double>(top_count) / top_n : 0.0; }
  double share_all() const { return all_n ? static_cast<double>(all_count) / all_n : 0.0; }
};

/// One test for each position and each cell of that position's pool in `pools` (60 for the
/// full space), in position then pool order. `top` must be a subset of `all`.
/// @throws std::invalid_argument when `top` is larger than `all`.
std::vector<CellTest> TestEffectiveness(const std::vector<Candidate>& top, const std::vector<Candidate>& all,
                                        const CellPools& pools);

/// effectiveness.md and effectiveness.csv in `dir`: every test, the cells whose Holm-adjusted p is
/// below `alpha` marked effective.
void WriteEffectiveness(const std::string& dir, const std::vector<CellTest>& tests, double alpha = 0.05);

/// The position's type: normal, attention or reduction.
const char* PositionType(int position);

}  // namespace nasgrasp
