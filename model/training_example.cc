#include "model/training_example.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace nasgrasp {

Point2 GroundTruthCentre(const GraspSample& sample) {
  if (sample.positives.empty()) return {(sample.rgb.cols - 1) / 2.0, (sample.rgb.rows - 1) / 2.0};
  Point2 c;
  for (const auto& r : sample.positives) {
    c.u += r.u;
    c.v += r.v;
  }
  c.u /= sample.positives.size();
  c.v /= sample.positives.size();
  return c;
}

cv::Mat ViewTransform(Point2 centre, double crop_size, int network_size, double rotation_rad) {
  // Rotating the view by +r turns image content counter-clockwise as seen (v points down).
  const double s = network_size / crop_size;
  const double c = std::cos(rotation_rad) * s, k = std::sin(rotation_rad) * s;
  const double half = (network_size - 1) / 2.0;
  cv::Mat M = (cv::Mat_<double>(2, 3) << c, k, 0, -k, c, 0);
  M.at<double>(0, 2) = half - (c * centre.u + k * centre.v);
  M.at<double>(1, 2) = half - (-k * centre.u + c * centre.v);
  return M;
}

torch::Tensor DrawTargets(const std::vector<GraspRectangle>& rects, int n, double width_scale_px) {
  cv::Mat maps[4];
  for (auto& m : maps) m = cv::Mat::zeros(n, n, CV_32FC1);
  for (const auto& r : rects) {
    GraspRectangle compact = r;
    compact.opening_px = r.opening_px / 3.0;
    const auto corners = compact.Corners();
    std::vector<cv::Point> poly;
    for (const auto& p : corners) poly.emplace_back(static_cast<int>(std::lround(p.u)), static_cast<int>(std::lround(p.v)));
    const double values[4] = {1.0, std::cos(2 * r.angle_rad), std::sin(2 * r.angle_rad),
                              std::min(1.0, r.opening_px / width_scale_px)};
    for (int m = 0; m < 4; ++m) cv::fillConvexPoly(maps[m], poly, cv::Scalar(values[m]));
  }
  std::vector<torch::Tensor> channels;
  for (auto& m : maps) channels.push_back(torch::from_blob(m.ptr<float>(), {1, n, n}, torch::kFloat32).clone());
  return torch::cat(channels, 0);
}

TrainingExample MakeExample(const GraspSample& sample, const ArchSpec& spec, const ExampleConfig& config,
                            std::mt19937_64* rng) {
  Point2 centre = GroundTruthCentre(sample);
  double rotation = 0.0, view = config.crop_size;
  if (config.augment.enabled && rng != nullptr) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0), zoom(config.augment.min_zoom, config.augment.max_zoom);
    rotation = config.augment.max_rotation_rad * unit(*rng);
    view = config.crop_size * zoom(*rng);
    centre.u += config.augment.max_shift_fraction * config.crop_size * unit(*rng);
    centre.v += config.augment.max_shift_fraction * config.crop_size * unit(*rng);
  }
  const int n = spec.input_size;
  const cv::Mat M = ViewTransform(centre, view, n, rotation);
  cv::Mat rgb, depth;
  if (!sample.rgb.empty()) cv::warpAffine(sample.rgb, rgb, M, cv::Size(n, n), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  // Nearest keeps holes as holes; PrepareInput fills them.
  if (!sample.depth.empty()) cv::warpAffine(sample.depth, depth, M, cv::Size(n, n), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  TrainingExample example;
  example.input = PrepareInput(rgb, depth, spec, CropBox{0, 0, n}).squeeze(0);
  const double scale = n / view;
  for (const auto& r : sample.positives) {
    GraspRectangle t = r;
    t.u = M.at<double>(0, 0) * r.u + M.at<double>(0, 1) * r.v + M.at<double>(0, 2);
    t.v = M.at<double>(1, 0) * r.u + M.at<double>(1, 1) * r.v + M.at<double>(1, 2);
    t.angle_rad = std::remainder(r.angle_rad + rotation, M_PI);
    if (t.angle_rad <= -M_PI / 2) t.angle_rad += M_PI;
    t.opening_px = r.opening_px * scale;
    t.jaw_px = r.jaw_px * scale;
    example.positives.push_back(t);
  }
  example.target = DrawTargets(example.positives, n, config.width_scale_px);
  return example;
}

}  // namespace nasgrasp
