#include "model/preprocess.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/support_surface.h"

namespace nasgrasp {

CropBox CropAround(int image_width, int image_height, double u, double v, int size) {
  size = std::min({size, image_width, image_height});
  CropBox crop;
  crop.size = size;
  crop.u0 = std::clamp(static_cast<int>(std::lround(u - size / 2.0)), 0, image_width - size);
  crop.v0 = std::clamp(static_cast<int>(std::lround(v - size / 2.0)), 0, image_height - size);
  return crop;
}

namespace {

cv::Mat CleanDepth(const cv::Mat& depth, bool inpaint) {
  cv::Mat d = depth.clone();
  cv::Mat holes = (d != d) | (d <= 0);  // NaN compares unequal to itself
  d.setTo(0.0f, holes);
  if (inpaint && cv::countNonZero(holes) > 0 && cv::countNonZero(holes) < d.total()) {
    // Inpaint on a depth image scaled to [0, 1]; OpenCV inpaints 32-bit float images directly.
    double lo, hi;
    cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, ~holes);
    cv::Mat scaled = (d - lo) / std::max(1e-6, hi - lo);
    scaled.setTo(0.0f, holes);
    cv::Mat filled;
    cv::inpaint(scaled, holes, filled, 3, cv::INPAINT_NS);
    d = filled * (hi - lo) + lo;
  }
  return d;
}

}  // namespace

torch::Tensor PrepareInput(const cv::Mat& rgb, const cv::Mat& depth, const ArchSpec& spec,
                           const CropBox& crop, const PreprocessConfig& config) {
  const bool want_depth = spec.input != "rgb", want_rgb = spec.input != "depth";
  const cv::Rect box(crop.u0, crop.v0, crop.size, crop.size);
  auto check = [&](const cv::Mat& image, int type, const char* what) {
    if (image.empty()) throw std::invalid_argument(std::string("the model needs a ") + what + " image");
    if (image.type() != type) throw std::invalid_argument(std::string(what) + " image has the wrong pixel type");
    if ((box & cv::Rect(0, 0, image.cols, image.rows)) != box) {
      throw std::invalid_argument(std::string("crop leaves the ") + what + " image");
    }
  };
  const int n = spec.input_size;
  std::vector<torch::Tensor> channels;  // each [1,1,n,n]
  if (want_depth) {
    check(depth, CV_32FC1, "depth");
    cv::Mat d = CleanDepth(depth(box), config.inpaint_depth);
    cv::resize(d, d, cv::Size(n, n), 0, 0, cv::INTER_LINEAR);
    double lo, hi;
    if (spec.depth_scaling == DepthScaling::kSupport) {
      // Height relative to the support surface, nothing behind it: the surface 0, objects negative.
      d = cv::min(d - FitSupportSurface(d), 0.0);
      cv::minMaxLoc(d, &lo, &hi);
      d = 1.0 + d / std::max(kMinSupportRangeM, -lo);  // surface 1, highest point 0
    } else {
      cv::minMaxLoc(d, &lo, &hi);
      d = (d - lo) / std::max(1e-6, hi - lo);  // [0, 1] over the crop; near = small
    }
    channels.push_back(torch::from_blob(d.ptr<float>(), {1, 1, n, n}, torch::kFloat32).clone());
  }
  if (want_rgb) {
    check(rgb, CV_8UC3, "RGB");
    cv::Mat c;
    cv::resize(rgb(box), c, cv::Size(n, n), 0, 0, cv::INTER_AREA);
    c.convertTo(c, CV_32FC3, 1.0 / 255.0, -0.5);
    auto t = torch::from_blob(c.ptr<float>(), {1, n, n, 3}, torch::kFloat32).permute({0, 3, 1, 2});
    channels.push_back(t.contiguous().clone());
  }
  return torch::cat(channels, 1);
}

FloatImage ToFloatImage(const torch::Tensor& maps, int channel) {
  const auto t = maps.select(1, channel).squeeze(0).contiguous().to(torch::kFloat32);
  FloatImage image;
  image.height = static_cast<int>(t.size(0));
  image.width = static_cast<int>(t.size(1));
  image.data.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  return image;
}

PixelGrasp CropToImage(const PixelGrasp& grasp, const CropBox& crop, int network_size) {
  const double scale = static_cast<double>(crop.size) / network_size;
  PixelGrasp out = grasp;
  // Pixel centres: network pixel i covers image [u0 + i*scale, u0 + (i+1)*scale).
  out.u = crop.u0 + (grasp.u + 0.5) * scale - 0.5;
  out.v = crop.v0 + (grasp.v + 0.5) * scale - 0.5;
  out.opening_px = grasp.opening_px * scale;
  out.jaw_px = grasp.jaw_px * scale;
  return out;
}

}  // namespace nasgrasp
