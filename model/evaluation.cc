#include "model/evaluation.h"

#include "model/detect_in_crop.h"

#include <chrono>
#include <stdexcept>

#include "model/preprocess.h"
#include "model/training_example.h"

namespace nasgrasp {

EvalResult Evaluate(GraspNetworkImpl& network, const std::vector<GraspSample>& samples,
                    const EvalConfig& config) {
  if (config.crop != "center" && config.crop != "gt") {
    throw std::invalid_argument("crop must be center or gt (got '" + config.crop + "')");
  }
  EvalResult result;
  result.parameters = CountParameters(network);
  network.eval();
  torch::NoGradGuard no_grad;
  PostprocessConfig post;
  post.top_k = 1;
  double seconds = 0.0, iou_sum = 0.0;
  for (const auto& s : samples) {
    const cv::Mat& any = s.rgb.empty() ? s.depth : s.rgb;
    Point2 centre{(any.cols - 1) / 2.0, (any.rows - 1) / 2.0};
    if (config.crop == "gt") centre = GroundTruthCentre(s);
    const CropBox crop = CropAround(any.cols, any.rows, centre.u, centre.v, config.crop_size);
    const CropDetection detection = DetectInCrop(network, s.rgb, s.depth, crop, {}, post);
    seconds += detection.seconds;
    SampleScore score;
    score.id = s.ref.id;
    if (!detection.grasps.empty()) {
      score.predicted = true;
      score.top = GraspRectangle::FromPixelGrasp(detection.grasps.front());
      score.correct = MatchesAny(score.top, s.positives, config.metric, &score.iou);
    }
    result.correct += score.correct;
    iou_sum += score.iou;
    result.samples.push_back(score);
  }
  result.n = static_cast<int>(samples.size());
  result.accuracy = result.n > 0 ? static_cast<double>(result.correct) / result.n : 0.0;
  result.mean_iou = result.n > 0 ? iou_sum / result.n : 0.0;
  result.fps = seconds > 0 ? result.n / seconds : 0.0;
  return result;
}

}  // namespace nasgrasp
