#include "app/arg_parsing.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nasgrasp::app {

std::vector<double> ParseNumberList(const std::string& flag, const std::string& text,
                                    std::size_t count, const std::string& fields) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  const std::string expected = flag + " expects " + fields;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      throw std::invalid_argument(expected + ", got '" + text + "' ('" + item +
                                  "' is not a number)");
    }
    if (used != item.size() || !std::isfinite(value)) {
      throw std::invalid_argument(expected + ", got '" + text + "' ('" + item +
                                  "' is not a finite number)");
    }
    values.push_back(value);
  }
  if (count != kAnyCount && values.size() != count) {
    throw std::invalid_argument(expected + ", got '" + text + "' (" +
                                std::to_string(values.size()) + " values)");
  }
  return values;
}

}  // namespace nasgrasp::app
