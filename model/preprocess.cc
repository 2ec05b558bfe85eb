#include "model/preprocess.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/depth_inpaint.h"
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
  if (inpaint && cv::countNonZero(holes) > 0 && cv::countNonZero(holes) < static_cast<int>(d.total())) d = InpaintDepth(d, holes);
  return d;
}

// [n,n] float32 metres -> [0, 1] (model/preprocess.h's two scalings).
cv::Mat ScaleDepthToUnit(cv::Mat d, DepthScaling scaling) {
  double lo, hi;
  if (scaling == DepthScaling::kSupport) {
    // Height relative to the support surface, nothing behind it: the surface 0, objects negative.
    d = cv::min(d - FitSupportSurface(d), 0.0);
    cv::minMaxLoc(d, &lo, &hi);
    return 1.0 + d / std::max(kMinSupportRangeM, -lo);  // surface 1, highest point 0
  }
  cv::minMaxLoc(d, &lo, &hi);
  return (d - lo) / std::max(1e-6, hi - lo);  // [0, 1] over the crop; near = small
}

// The image region of `crop`, checked against `image`. @throws std::invalid_argument.
cv::Rect CheckedBox(const cv::Mat& image, int type, const char* what, const CropBox& crop) {
  const cv::Rect box(crop.u0, crop.v0, crop.size, crop.size);
  if (image.empty()) throw std::invalid_argument(std::string("the model needs a ") + what + " image");
  if (image.type() != type) throw std::invalid_argument(std::string(what) + " image has the wrong pixel type");
  if ((box & cv::Rect(0, 0, image.cols, image.rows)) != box) {
    throw std::invalid_argument(std::string("crop leaves the ") + what + " image");
  }
  return box;
}

// [n,n] float32 depth of an exported network's input (MapInputConfig's units and normalisation).
cv::Mat MapDepthChannel(const cv::Mat& depth, const CropBox& crop, const MapInputConfig& config) {
  const int n = config.size;
  cv::Mat d = CleanDepth(depth(CheckedBox(depth, CV_32FC1, "depth", crop)), config.inpaint_depth);
  cv::resize(d, d, cv::Size(n, n), 0, 0, cv::INTER_LINEAR);
  const std::string& norm = config.depth_normalisation;
  if (norm == "minmax") return ScaleDepthToUnit(d, DepthScaling::kCrop);
  if (norm == "support") return ScaleDepthToUnit(d, DepthScaling::kSupport);
  if (config.depth_units == "mm") d *= 1000.0;
  if (norm == "mean_subtract_clip") {
    cv::Mat out = d - cv::mean(d)[0];
    return cv::max(cv::min(out, 1.0), -1.0);
  }
  return d;  // none
}

}  // namespace

torch::Tensor PrepareMapInput(const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                              const MapInputConfig& config) {
  const int n = config.size;
  cv::Mat d, c;  // [n,n] float32; [n,n,3] float32 r, g, b
  if (config.uses_depth()) d = MapDepthChannel(depth, crop, config);
  if (config.uses_rgb()) {
    cv::resize(rgb(CheckedBox(rgb, CV_8UC3, "RGB", crop)), c, cv::Size(n, n), 0, 0, cv::INTER_AREA);
    c.convertTo(c, CV_32FC3, config.rgb_scale);
    if (config.rgb_mean_mode == "image") {
      const cv::Scalar m = cv::mean(c);
      c -= cv::Scalar::all((m[0] + m[1] + m[2]) / 3.0);
    } else if (config.rgb_mean_mode == "fixed") {
      c -= cv::Scalar(config.rgb_mean.x(), config.rgb_mean.y(), config.rgb_mean.z());
    }
  }
  std::vector<cv::Mat> rgb_planes;
  if (!c.empty()) cv::split(c, rgb_planes);
  auto tensor = torch::empty({1, static_cast<long>(config.channels.size()), n, n}, torch::kFloat32);
  for (std::size_t k = 0; k < config.channels.size(); ++k) {
    const std::string& name = config.channels[k];
    const cv::Mat& plane = name == "depth" ? d : rgb_planes[name == "r" ? 0 : name == "g" ? 1 : 2];
    std::memcpy(tensor[0][static_cast<long>(k)].data_ptr<float>(), plane.ptr<float>(), sizeof(float) * n * n);
  }
  return tensor;
}

torch::Tensor PrepareInput(const cv::Mat& rgb, const cv::Mat& depth, const ArchSpec& spec,
                           const CropBox& crop, const PreprocessConfig& config) {
  const bool want_depth = spec.input != "rgb", want_rgb = spec.input != "depth";
  const int n = spec.input_size;
  std::vector<torch::Tensor> channels;  // each [1,1,n,n]
  if (want_depth) {
    cv::Mat d = CleanDepth(depth(CheckedBox(depth, CV_32FC1, "depth", crop)), config.inpaint_depth);
    cv::resize(d, d, cv::Size(n, n), 0, 0, cv::INTER_LINEAR);
    d = ScaleDepthToUnit(d, spec.depth_scaling);
    channels.push_back(torch::from_blob(d.ptr<float>(), {1, 1, n, n}, torch::kFloat32).clone());
  }
  if (want_rgb) {
    cv::Mat c;
    cv::resize(rgb(CheckedBox(rgb, CV_8UC3, "RGB", crop)), c, cv::Size(n, n), 0, 0, cv::INTER_AREA);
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
