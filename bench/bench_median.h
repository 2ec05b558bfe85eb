#pragma once
// The median the benchmarks quote: the middle value of an odd count, the upper of the two middle
// ones of an even count.

#include <algorithm>
#include <vector>

namespace nasgrasp::bench {

inline double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace nasgrasp::bench
