#pragma once
// Validators for config fields (see config_fields.h): callables that return "" for a good value
// and otherwise what was expected, e.g. "must be in (0, 250]". Header-only and free of YAML, so
// the config structs in sim/ can name them in their Serialize.

#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace nasgrasp {

struct NoCheck {
  template <typename T>
  std::string operator()(const T&) const {
    return "";
  }
};

namespace internal {
inline std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}
}  // namespace internal

/// lo <= v <= hi, either end open when asked; "" for a good value.
struct InRange {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  std::string operator()(double v) const {
    const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (ok) return "";
    return std::string("must be in ") + (lo_open ? "(" : "[") + internal::Number(lo) + ", " + internal::Number(hi) +
           (hi_open ? ")" : "]") + " (got " + internal::Number(v) + ")";
  }
};

struct Positive {
  std::string operator()(double v) const { return v > 0 ? "" : "must be > 0 (got " + internal::Number(v) + ")"; }
};

struct AtLeast {
  double lo;
  std::string operator()(double v) const {
    return v >= lo ? "" : "must be >= " + internal::Number(lo) + " (got " + internal::Number(v) + ")";
  }
};

struct NonEmpty {
  std::string operator()(const std::string& v) const { return v.empty() ? "missing" : ""; }
};

/// One of a few texts.
struct OneOfText {
  std::vector<std::string> valid;
  std::string operator()(const std::string& v) const {
    std::string list;
    for (const auto& t : valid) {
      if (t == v) return "";
      list += (list.empty() ? "" : ", ") + t;
    }
    return "must be one of " + list + " (got '" + v + "')";
  }
};

/// A range [low, high] with low <= high.
struct Interval {
  std::string operator()(const std::vector<double>& v) const {
    if (v.size() != 2) return "expected [low, high] (got " + std::to_string(v.size()) + " values)";
    if (v[0] <= v[1]) return "";
    return "expected [low, high] with low <= high (got [" + internal::Number(v[0]) + ", " + internal::Number(v[1]) + "])";
  }
};

}  // namespace nasgrasp
