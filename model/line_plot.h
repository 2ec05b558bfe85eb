#pragma once
// Line and scatter plots written as PNG with OpenCV (loss curves, accuracy against parameters).

#include <string>
#include <utility>
#include <vector>

namespace nasgrasp {

struct PlotSeries {
  explicit PlotSeries(std::string name = "") : label(std::move(name)) {}
  std::string label;
  std::vector<double> x, y;
  unsigned char rgb[3] = {31, 119, 180};
  bool points = false;  ///< scatter instead of a line
};

struct PlotConfig {
  std::string title, x_label, y_label;
  int width = 800, height = 500;
  bool log_y = false;
};

/// @throws std::runtime_error when the file cannot be written or there is nothing to draw.
void WritePlot(const std::string& path, const std::vector<PlotSeries>& series, const PlotConfig& config);

}  // namespace nasgrasp
