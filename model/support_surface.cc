#include "model/support_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace nasgrasp {
namespace {

constexpr int kTerms = 6;

void Terms(double x, double y, double* t) {
  t[0] = 1.0;
  t[1] = x;
  t[2] = y;
  t[3] = x * x;
  t[4] = x * y;
  t[5] = y * y;
}

// The fitted inverse depth at terms t, turned back into depth.
double SurfaceDepth(const cv::Mat& coef, const double* t) {
  double inverse = 0.0;
  for (int a = 0; a < kTerms; ++a) inverse += coef.at<double>(a) * t[a];
  return 1.0 / std::max(inverse, 1e-6);
}

double Median(std::vector<double> values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

cv::Mat FitSupportSurface(const cv::Mat& depth, const SupportSurfaceConfig& config) {
  if (depth.empty() || depth.type() != CV_32FC1) throw std::invalid_argument("support surface: needs a CV_32FC1 depth");
  const double sx = 2.0 / std::max(1, depth.cols - 1), sy = 2.0 / std::max(1, depth.rows - 1);
  struct Sample {
    double t[kTerms];
    double z, inverse;  // depth and 1 / depth
  };
  std::vector<Sample> samples;
  for (int v = 0; v < depth.rows; v += config.stride) {
    for (int u = 0; u < depth.cols; u += config.stride) {
      Sample s;
      Terms(u * sx - 1.0, v * sy - 1.0, s.t);
      s.z = depth.at<float>(v, u);
      if (!(s.z > 0.0)) continue;
      s.inverse = 1.0 / s.z;
      samples.push_back(s);
    }
  }
  if (samples.size() < 2 * kTerms) return depth.clone();  // nothing to fit: no height anywhere
  cv::Mat coef = cv::Mat::zeros(kTerms, 1, CV_64F);
  std::vector<bool> inlier(samples.size(), true);
  for (int it = 0; it < config.iterations; ++it) {
    cv::Mat normal = cv::Mat::zeros(kTerms, kTerms, CV_64F), rhs = cv::Mat::zeros(kTerms, 1, CV_64F);
    int used = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!inlier[i]) continue;
      ++used;
      for (int a = 0; a < kTerms; ++a) {
        rhs.at<double>(a) += samples[i].t[a] * samples[i].inverse;
        for (int b = 0; b < kTerms; ++b) normal.at<double>(a, b) += samples[i].t[a] * samples[i].t[b];
      }
    }
    if (used < 2 * kTerms) break;  // keep the last fit
    cv::solve(normal, rhs, coef, cv::DECOMP_SVD);
    std::vector<double> residual(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      residual[i] = samples[i].z - SurfaceDepth(coef, samples[i].t);
    }
    std::vector<double> kept;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (inlier[i]) kept.push_back(residual[i]);
    }
    const double centre = Median(kept);
    for (double& r : kept) r = std::abs(r - centre);
    const double band = std::max(config.min_band_m, 2.5 * 1.4826 * Median(kept));
    for (std::size_t i = 0; i < samples.size(); ++i) inlier[i] = std::abs(residual[i] - centre) < band;
  }
  cv::Mat surface(depth.size(), CV_32FC1);
  double t[kTerms];
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      Terms(u * sx - 1.0, v * sy - 1.0, t);
      surface.at<float>(v, u) = static_cast<float>(SurfaceDepth(coef, t));
    }
  }
  return surface;
}

}  // namespace nasgrasp
