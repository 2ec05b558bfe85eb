#pragma once
// What a generated dataset holds (`nasgrasp dataset stats`): scenes, distinct objects and their
// families, experiment objects among them, attempts and positives, positives per image, and two
// pictures: a histogram of positives per image and a contact sheet of labelled images.

#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "model/grasp_rectangle.h"

namespace nasgrasp {

struct DatasetStats {
  int scenes = 0;             ///< scenes with their images and grasps on disk
  int failed_scenes = 0;      ///< recorded as failed (physics blow-ups)
  int piles = 0;              ///< scenes with more than one object
  int objects = 0;            ///< distinct objects over all scenes
  int experiment_objects = 0; ///< of those, catalogue objects the experiments use
  std::map<std::string, int> families;  ///< distinct objects per family ("catalogue" for those)
  long attempts = 0, executed = 0, successes = 0;  ///< rows of the attempts files; executed: planned
  long positives = 0;         ///< rectangles in the grasps files
  double positives_mean = 0.0, positives_median = 0.0;  ///< per image
  std::map<std::string, int> presets;   ///< scenes per camera preset
  /// Per scene, in path order: its files' common stem (DIR/NAME) and its number of positives.
  std::vector<std::string> scene_stems;
  std::vector<int> positives_per_image;
};

/// Reads every scene of `dir`. @throws std::runtime_error naming a file that cannot be read, or
/// `dir` when it is missing or holds neither a scene nor a `_dataset.yaml`.
DatasetStats ComputeDatasetStats(const std::string& dir);
std::string DatasetStatsJson(const DatasetStats& stats);
/// Writes <out_dir>/positives_histogram.png and <out_dir>/contact_sheet.png: 25 of the scenes of
/// `stats` spread over the dataset, each cropped around its grasps (ContactSheetCrop) with up to 8
/// of them drawn and its number of positives. Returns the two paths.
std::pair<std::string, std::string> WriteDatasetPictures(const DatasetStats& stats, const std::string& out_dir);

/// A contact sheet's tiles are kTileW x kTileH, the images' 4:3.
constexpr int kTileW = 256, kTileH = 192;
/// The part of an image a tile shows: the grasps' corners with a 24 px margin, at the tiles'
/// aspect, at least a quarter of the image wide, inside the image; the whole image without grasps.
cv::Rect ContactSheetCrop(const std::vector<GraspRectangle>& grasps, const cv::Size& image);

}  // namespace nasgrasp
