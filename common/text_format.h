#pragma once
// Numbers in messages for people: one place for how they are printed.

#include <cstdio>
#include <string>

namespace nasgrasp {

/// `value` with `decimals` digits after the point ("%.*f").
inline std::string FormatFixed(double value, int decimals = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

/// A length given in metres, printed in millimetres: "12.3 mm".
inline std::string Millimetres(double metres, int decimals = 1) { return FormatFixed(1000.0 * metres, decimals) + " mm"; }

}  // namespace nasgrasp
