#include "model/training_example.h"

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/seeding.h"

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

namespace {

// The middle third of a rectangle along its opening, the full jaw size across.
std::vector<cv::Point> TargetPolygon(const GraspRectangle& r) {
  GraspRectangle compact = r;
  compact.opening_px = r.opening_px / 3.0;
  std::vector<cv::Point> poly;
  for (const auto& p : compact.Corners()) poly.emplace_back(static_cast<int>(std::lround(p.u)), static_cast<int>(std::lround(p.v)));
  return poly;
}

// The four map values a positive rectangle stands for.
std::array<double, 4> TargetValues(const GraspRectangle& r, double width_scale_px) {
  return {1.0, std::cos(2 * r.angle_rad), std::sin(2 * r.angle_rad), std::min(1.0, r.opening_px / width_scale_px)};
}

}  // namespace

const char* QualityLabelName(QualityLabel label) {
  return label == QualityLabel::kPositives ? "positives" : "success-rate";
}

QualityLabel ParseQualityLabel(const std::string& text) {
  if (text == "positives") return QualityLabel::kPositives;
  if (text == "success-rate") return QualityLabel::kSuccessRate;
  throw std::invalid_argument("labels '" + text + "' unknown (valid: positives, success-rate)");
}

torch::Tensor DrawTargets(const std::vector<GraspRectangle>& positives, const std::vector<GraspRectangle>& failures,
                          int n, double width_scale_px, QualityLabel labels) {
  cv::Mat maps[4];
  for (auto& m : maps) m = cv::Mat::zeros(n, n, CV_32FC1);
  if (labels == QualityLabel::kPositives) {
    for (const auto& r : positives) {
      const auto poly = TargetPolygon(r);
      const auto values = TargetValues(r, width_scale_px);
      for (int m = 0; m < 4; ++m) cv::fillConvexPoly(maps[m], poly, cv::Scalar(values[m]));
    }
  } else {
    // Sums over the rectangles covering each pixel, then means.
    cv::Mat successes = cv::Mat::zeros(n, n, CV_32FC1), tried = cv::Mat::zeros(n, n, CV_32FC1);
    cv::Mat cover_image(n, n, CV_8UC1);
    const auto accumulate = [&](const GraspRectangle& r, bool success) {
      const std::vector<cv::Point> poly = TargetPolygon(r);
      const cv::Rect box = cv::boundingRect(poly) & cv::Rect(0, 0, n, n);  // only the pixels it can cover
      if (box.empty()) return;
      cv::Mat cover = cover_image(box);
      cover.setTo(0);
      std::vector<cv::Point> local = poly;
      for (auto& p : local) p -= box.tl();
      cv::fillConvexPoly(cover, local, cv::Scalar(1));
      cv::Mat t = tried(box);
      cv::add(t, cv::Scalar(1.0), t, cover);
      if (!success) return;
      cv::Mat s = successes(box);
      cv::add(s, cv::Scalar(1.0), s, cover);
      const auto values = TargetValues(r, width_scale_px);
      for (int m = 1; m < 4; ++m) {
        cv::Mat roi = maps[m](box);
        cv::add(roi, cv::Scalar(values[m]), roi, cover);
      }
    };
    for (const auto& r : positives) accumulate(r, true);
    for (const auto& r : failures) accumulate(r, false);
    cv::divide(successes, cv::max(tried, 1.0), maps[0]);
    for (int m = 1; m < 4; ++m) cv::divide(maps[m], cv::max(successes, 1.0), maps[m]);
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
  const auto to_view = [&](const GraspRectangle& r) {
    GraspRectangle t = r;
    t.u = M.at<double>(0, 0) * r.u + M.at<double>(0, 1) * r.v + M.at<double>(0, 2);
    t.v = M.at<double>(1, 0) * r.u + M.at<double>(1, 1) * r.v + M.at<double>(1, 2);
    t.angle_rad = std::remainder(r.angle_rad + rotation, M_PI);
    if (t.angle_rad <= -M_PI / 2) t.angle_rad += M_PI;
    t.opening_px = r.opening_px * scale;
    t.jaw_px = r.jaw_px * scale;
    return t;
  };
  for (const auto& r : sample.positives) example.positives.push_back(to_view(r));
  if (config.labels == QualityLabel::kSuccessRate) {
    for (const auto& r : sample.failures) example.failures.push_back(to_view(r));
  }
  example.target = DrawTargets(example.positives, example.failures, n, config.width_scale_px, config.labels);
  return example;
}

TrainingBatch MakeTrainingBatch(const std::vector<GraspSample>& samples, const std::vector<int>& indices,
                                const ArchSpec& spec, const ExampleConfig& view, std::uint64_t augment_seed) {
  if (indices.empty()) throw std::invalid_argument("a training batch needs at least one sample");
  std::vector<torch::Tensor> inputs, targets;
  for (int i : indices) {
    std::mt19937_64 rng(ItemSeed(augment_seed, i));
    const TrainingExample ex = MakeExample(samples.at(i), spec, view, &rng);
    inputs.push_back(ex.input);
    targets.push_back(ex.target);
  }
  return {torch::stack(inputs), torch::stack(targets)};
}

}  // namespace nasgrasp
