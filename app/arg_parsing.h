#pragma once
// Parsing of comma-separated numeric flags such as --object-pose X,Y,YAW.

#include <string>
#include <vector>

namespace nasgrasp::app {

/// Splits "a,b,c" into exactly `count` finite numbers.
/// @throws std::invalid_argument naming `flag`, the text and the expected fields.
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text,
                                    std::size_t count, const std::string& fields);

}  // namespace nasgrasp::app
