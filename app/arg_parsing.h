#pragma once
// Parsing of comma-separated numeric flags such as --object-pose X,Y,YAW.

#include <string>
#include <vector>

namespace nasgrasp::app {

inline constexpr std::size_t kAnyCount = static_cast<std::size_t>(-1);

/// Splits "a,b,c" into exactly `count` finite numbers (any number when count is kAnyCount).
/// @throws std::invalid_argument naming `flag`, the text and the expected fields.
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text,
                                    std::size_t count, const std::string& fields);

}  // namespace nasgrasp::app
