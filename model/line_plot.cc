#include "model/line_plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace nasgrasp {
namespace {

std::string Tick(double v) {
  char text[32];
  if (v != 0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-2)) {
    std::snprintf(text, sizeof(text), "%.1e", v);
  } else {
    std::snprintf(text, sizeof(text), "%.3g", v);
  }
  return text;
}

}  // namespace

void WritePlot(const std::string& path, const std::vector<PlotSeries>& series, const PlotConfig& config) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto ty = [&](double y) { return config.log_y ? std::log10(std::max(y, 1e-12)) : y; };
  for (const auto& s : series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i]));
      y1 = std::max(y1, ty(s.y[i]));
    }
  }
  if (!std::isfinite(x0)) throw std::runtime_error(path + ": nothing to plot");
  if (x1 - x0 < 1e-12) { x0 -= 0.5; x1 += 0.5; }
  if (y1 - y0 < 1e-12) { y0 -= 0.5; y1 += 0.5; }
  const double pad_y = 0.05 * (y1 - y0);
  y0 -= pad_y;
  y1 += pad_y;
  const int W = config.width, H = config.height, left = 80, right = 20, top = 40, bottom = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>(left + (x - x0) / (x1 - x0) * (W - left - right)),
                     static_cast<int>(H - bottom - (ty(y) - y0) / (y1 - y0) * (H - top - bottom)));
  };
  const cv::Scalar black(0, 0, 0), grey(210, 210, 210);
  for (int k = 0; k <= 5; ++k) {
    const double xv = x0 + (x1 - x0) * k / 5, yv = y0 + (y1 - y0) * k / 5;
    const int xp = left + (W - left - right) * k / 5, yp = H - bottom - (H - top - bottom) * k / 5;
    cv::line(img, {xp, top}, {xp, H - bottom}, grey, 1);
    cv::line(img, {left, yp}, {W - right, yp}, grey, 1);
    cv::putText(img, Tick(xv), {xp - 20, H - bottom + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
    cv::putText(img, Tick(config.log_y ? std::pow(10.0, yv) : yv), {5, yp + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {W - right, H - bottom}, black, 1);
  cv::putText(img, config.title, {left, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1, cv::LINE_AA);
  cv::putText(img, config.x_label, {W / 2 - 40, H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv::LINE_AA);
  cv::putText(img, config.y_label + (config.log_y ? " (log)" : ""), {5, top - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              black, 1, cv::LINE_AA);
  int legend_y = top + 18;
  for (const auto& s : series) {
    const cv::Scalar colour(s.rgb[2], s.rgb[1], s.rgb[0]);
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.push_back(px(s.x[i], s.y[i]));
    }
    if (s.points) {
      for (const auto& p : pts) cv::circle(img, p, 4, colour, cv::FILLED, cv::LINE_AA);
    } else if (pts.size() > 1) {
      cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
    } else if (pts.size() == 1) {
      cv::circle(img, pts[0], 3, colour, cv::FILLED, cv::LINE_AA);
    }
    if (!s.label.empty()) {
      cv::line(img, {W - right - 170, legend_y - 4}, {W - right - 150, legend_y - 4}, colour, 3);
      cv::putText(img, s.label, {W - right - 145, legend_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
      legend_y += 18;
    }
  }
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace nasgrasp
