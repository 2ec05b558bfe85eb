#pragma once
// The one path from an image crop to ranked grasps in image pixels, used by evaluation, the
// trials and `nasgrasp detect`: prepare the input -> predict the maps -> extract the grasps ->
// map them back out of the crop.

#include <torch/torch.h>

#include <opencv2/core.hpp>
#include <vector>

#include "model/grasp_network.h"
#include "model/grasp_postprocess.h"
#include "model/preprocess.h"

namespace nasgrasp {

struct CropDetection {
  std::vector<PixelGrasp> grasps;  ///< best first, in image pixels
  torch::Tensor input;             ///< [1,C,S,S] float32: what the network saw (for views and CAMs)
  GraspMaps maps;                  ///< the network's maps over the crop
  double seconds = 0.0;            ///< prediction and post-processing (not the preparation)
};

/// rgb: CV_8UC3 RGB, depth: CV_32FC1 metres (either may be empty when the network does not use it).
/// Runs without gradients. @throws std::invalid_argument from PrepareInput / Predict.
CropDetection DetectInCrop(GraspNetworkImpl& network, const cv::Mat& rgb, const cv::Mat& depth, const CropBox& crop,
                           const PreprocessConfig& pre = {}, const PostprocessConfig& post = {});

}  // namespace nasgrasp
