#pragma once
// Scores a grasp network on dataset samples with the rectangle metric (top-1 prediction against
// any positive rectangle), the mean IoU of the top-1 prediction with its best-overlapping truth,
// and the inference rate. Two crop conventions: `gt` (a square centred on the mean of the ground-
// truth rectangles: the published convention, which uses the labels) and `center` (the image
// centre: no labels used).

#include <string>
#include <vector>

#include "model/grasp_dataset.h"
#include "model/grasp_network.h"
#include "model/grasp_rectangle.h"

namespace nasgrasp {

struct EvalConfig {
  std::string crop = "center";  ///< center or gt
  int crop_size = 224;          ///< image pixels the network sees (resized to its input size)
  RectangleMetric metric;
};

struct SampleScore {
  std::string id;
  bool correct = false;
  double iou = 0.0;            ///< top-1 prediction vs. its best-overlapping truth
  bool predicted = false;      ///< false when no peak passed the quality threshold
  GraspRectangle top;          ///< in image pixels
};

struct EvalResult {
  int n = 0, correct = 0;
  double accuracy = 0.0, mean_iou = 0.0;
  double fps = 0.0;            ///< network + post-processing, images per second
  std::int64_t parameters = 0;
  std::vector<SampleScore> samples;
};

/// Evaluates `samples` (already loaded). @throws std::invalid_argument for an unknown crop.
EvalResult Evaluate(GraspNetworkImpl& network, const std::vector<GraspSample>& samples,
                    const EvalConfig& config);

}  // namespace nasgrasp
