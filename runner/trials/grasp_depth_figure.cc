#include "runner/trials/grasp_depth_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace nasgrasp {
namespace {

constexpr int kWidth = 800, kHeight = 450, kMargin = 40;
constexpr double kHalfSpan_m = 0.08;  // the profile from -8 to +8 cm along the closing line

struct Axes {
  double z_top_m;
  cv::Point At(double s, double z) const {
    const double x = (s + kHalfSpan_m) / (2 * kHalfSpan_m) * (kWidth - 2 * kMargin) + kMargin;
    const double y = kHeight - kMargin - z / z_top_m * (kHeight - 2 * kMargin - 20);
    return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
  }
};

void Label(cv::Mat* img, const std::string& text, cv::Point at, cv::Scalar colour) {
  cv::putText(*img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat DrawGraspDepthFigure(const CameraConfig& camera, const RgbdFrame& frame, const PixelGraspPlan& plan,
                             const PixelGraspConfig& config, const GripperPlanning& planning) {
  const GripperConfig& g = planning.gripper;
  const GraspCommand& c = plan.candidate;
  const Eigen::Vector2d centre = c.p_WT.head<2>(), along(std::cos(c.yaw), std::sin(c.yaw));
  std::vector<std::pair<double, double>> profile;  // (s, z), the highest surface in 1 mm columns
  for (double s = -kHalfSpan_m; s <= kHalfSpan_m + 1e-9; s += 0.001) {
    const double z = HighestSurface(camera, frame, centre + s * along, along, 0.0005, 0.0015, MedianFootprints(config));
    if (std::isfinite(z)) profile.emplace_back(s, z);
  }
  const double tcp = c.p_WT.z();
  Axes axes{std::max(0.1, tcp + g.palm_above_tcp_m + 0.03)};
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::line(img, axes.At(-kHalfSpan_m, 0), axes.At(kHalfSpan_m, 0), cv::Scalar(170, 170, 170), 1);
  for (std::size_t i = 1; i < profile.size(); ++i) {
    cv::line(img, axes.At(profile[i - 1].first, profile[i - 1].second), axes.At(profile[i].first, profile[i].second),
             cv::Scalar(60, 60, 60), 2, cv::LINE_AA);
  }
  const double half_open = 0.5 * DescentOpening(planning.sequence, g.stroke_m, c.width_m);
  const cv::Scalar finger_colour = plan.command ? cv::Scalar(40, 140, 240) : cv::Scalar(60, 60, 220);
  for (const double side : {-1.0, 1.0}) {
    cv::rectangle(img, axes.At(side * half_open, tcp + g.palm_above_tcp_m),
                  axes.At(side * (half_open + g.pad_thickness_m), tcp - g.tip_below_tcp_m), finger_colour, cv::FILLED);
  }
  const double half_palm = 0.5 * g.palm_size_m.y();
  cv::rectangle(img, axes.At(-half_palm, tcp + g.palm_above_tcp_m + 0.012), axes.At(half_palm, tcp + g.palm_above_tcp_m),
                cv::Scalar(90, 90, 90), cv::FILLED);
  cv::drawMarker(img, axes.At(0.0, tcp), cv::Scalar(0, 0, 200), cv::MARKER_CROSS, 16, 2);
  char text[160];
  std::snprintf(text, sizeof(text), "surface along the closing line; fingers and palm at the planned TCP z = %.0f mm",
                1000 * tcp);
  Label(&img, text, {10, 18}, cv::Scalar(0, 0, 0));
  Label(&img, plan.command ? std::string("finger check: accepted") : "finger check: rejected: " + plan.problem,
        {10, 38}, plan.command ? cv::Scalar(0, 120, 0) : cv::Scalar(0, 0, 200));
  Label(&img, "-8 cm", axes.At(-kHalfSpan_m, 0) + cv::Point(-10, 18), cv::Scalar(90, 90, 90));
  Label(&img, "+8 cm", axes.At(kHalfSpan_m, 0) + cv::Point(-30, 18), cv::Scalar(90, 90, 90));
  Label(&img, "table", axes.At(-kHalfSpan_m, 0) + cv::Point(0, -6), cv::Scalar(90, 90, 90));
  return img;
}

}  // namespace nasgrasp
