#pragma once
// A non-learned baseline: antipodal top-down grasps found on the depth image alone. Objects are
// pixels standing out of the table (the farthest large surface); a candidate is a centre on an
// object and a closing line through it; it is kept when the object's width along the line fits
// the gripper, both jaws land on free space beside the object, and the object's outline at both
// contacts faces the closing line within the friction cone.

#include <vector>

#include "model/grasp_postprocess.h"

namespace nasgrasp {

struct AntipodalConfig {
  double object_height_m = 0.005;  ///< pixels this much above the table belong to objects
  double table_percentile = 0.9;   ///< the table depth is this percentile of valid depths
  int stride_px = 3;               ///< spacing of candidate centres
  int median_px = 5;               ///< median filter of the depth first (3 or 5; 0 = none)
  int angles = 12;                 ///< closing directions tried over 180 degrees
  double max_opening_px = 120.0;   ///< the gripper's stroke in the image (85 mm at the object)
  double jaw_margin_px = 4.0;      ///< free space needed beyond each contact
  double jaw_px = 20.0;            ///< jaw size reported for the rectangle
  double friction_cone_rad = 0.35; ///< outline normals within this of the closing line (20 deg)
  int top_k = 5;
  int min_distance_px = 10;
};

/// The best grasps, best first, in the convention of model/grasp_postprocess.h.
/// `depth` in metres (0 = hole). Returns nothing when no object stands out of the table.
std::vector<PixelGrasp> DetectAntipodalGrasps(const FloatImage& depth,
                                              const AntipodalConfig& config = {});

/// The median of the valid depths [m] (holes, 0 or not finite, do not count; 0 when none).
double MedianValidDepth(const FloatImage& depth);

/// DetectAntipodalGrasps with max_opening_px set to the gripper's stroke [m] as seen at the
/// median valid depth with focal length fx [px] (config's value kept when there is no depth):
/// the one way trials, `nasgrasp detect` and the dataset generator size the heuristic.
std::vector<PixelGrasp> DetectAntipodalGraspsForStroke(const FloatImage& depth, double fx_px, double stroke_m,
                                                       AntipodalConfig config = {});

}  // namespace nasgrasp
