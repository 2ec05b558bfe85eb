#include "model/detect_in_crop.h"

#include <chrono>

namespace nasgrasp {

CropDetection DetectInCrop(GraspNetworkImpl& network, const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                           const PreprocessConfig& pre, const PostprocessConfig& post) {
  CropDetection d;
  d.input = PrepareInput(rgb, depth, network.spec, crop, pre);
  const auto t0 = std::chrono::steady_clock::now();
  {
    torch::NoGradGuard no_grad;
    d.maps = network.Predict(d.input);
  }
  for (const auto& g : ExtractGrasps(ToFloatImage(d.maps.quality), ToFloatImage(d.maps.cos2),
                                     ToFloatImage(d.maps.sin2), ToFloatImage(d.maps.width), post)) {
    d.grasps.push_back(CropToImage(g, crop, network.spec.input_size));
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

}  // namespace nasgrasp
