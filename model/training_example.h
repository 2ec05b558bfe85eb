#pragma once
// From a dataset sample to what the network trains on: a square view of the image (centred on the
// ground-truth grasps, optionally rotated, zoomed and shifted), prepared like inference input, and
// the four target maps drawn from the positive rectangles (GG-CNN's convention: the middle third
// of each rectangle along its opening, the full jaw size across).

#include <torch/torch.h>

#include <random>

#include "model/grasp_dataset.h"
#include "model/grasp_network.h"
#include "model/preprocess.h"

namespace nasgrasp {

struct AugmentConfig {
  bool enabled = false;
  double max_rotation_rad = 3.14159265358979323846;  ///< uniform in [-max, max]
  double min_zoom = 0.8, max_zoom = 1.0;  ///< view side = crop_size * zoom
  double max_shift_fraction = 0.2;        ///< of the crop size, each axis
};

/// What the quality map learns. kPositives: 1 on every positive rectangle (GG-CNN's convention).
/// kSuccessRate: per pixel, the fraction of the candidates covering it that succeeded (positives,
/// and a simulated dataset's failures and finger-check rejections: ReadAttemptFailures), angle and
/// width averaged over the positives; the same as kPositives where a sample has no failures,
/// except for that averaging.
enum class QualityLabel { kPositives, kSuccessRate };
const char* QualityLabelName(QualityLabel label);
/// "positives" or "success-rate". @throws std::invalid_argument naming the valid values.
QualityLabel ParseQualityLabel(const std::string& text);

struct ExampleConfig {
  int crop_size = 224;     ///< side of the image region the network sees [px] (resized to spec.input_size)
  double width_scale_px = 150.0;  ///< width target = opening [network px] / this
  QualityLabel labels = QualityLabel::kPositives;
  AugmentConfig augment;
};

struct TrainingExample {
  torch::Tensor input;   ///< [C, n, n]
  torch::Tensor target;  ///< [4, n, n]: quality, cos 2theta, sin 2theta, width
  std::vector<GraspRectangle> positives;  ///< in network pixels
  std::vector<GraspRectangle> failures;   ///< in network pixels
};

/// The mean of the positive rectangles' centres (the published crop centre); image centre when
/// there are none.
Point2 GroundTruthCentre(const GraspSample& sample);

/// @throws std::invalid_argument when the sample lacks an image the architecture needs.
TrainingExample MakeExample(const GraspSample& sample, const ArchSpec& spec, const ExampleConfig& config,
                            std::mt19937_64* rng);

struct TrainingBatch {
  torch::Tensor x;  ///< [B, C, n, n]
  torch::Tensor y;  ///< [B, 4, n, n]
};

/// The examples of samples[i] for i in `indices`, stacked in that order. Example i's view is drawn
/// from its own stream, ItemSeed(augment_seed, i), so it does not depend on the batch it falls in.
/// @throws std::invalid_argument for no indices, or as MakeExample.
TrainingBatch MakeTrainingBatch(const std::vector<GraspSample>& samples, const std::vector<int>& indices,
                                const ArchSpec& spec, const ExampleConfig& view, std::uint64_t augment_seed);

/// The view transform used by MakeExample without augmentation: image -> network pixels.
cv::Mat ViewTransform(Point2 centre, double crop_size, int network_size, double rotation_rad);

/// Draws the target maps [4, n, n] of rectangles given in network pixels (kPositives: the last
/// rectangle drawn sets a pixel's angle and width; kSuccessRate: see QualityLabel).
torch::Tensor DrawTargets(const std::vector<GraspRectangle>& positives, const std::vector<GraspRectangle>& failures,
                          int n, double width_scale_px, QualityLabel labels);

}  // namespace nasgrasp
