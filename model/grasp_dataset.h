#pragma once
// Grasp datasets on disk: Cornell (pcdXXXXr.png + pcdXXXXd.tiff or the original pcdXXXX.txt point
// cloud; pcdXXXXcpos.txt rectangles), Jacquard (<scene>_<object>_RGB.png, perfect or stereo depth,
// grasps.txt) and the project's simulated dataset (Jacquard's format). Formats and pitfalls:
// ../shared/data/README.md. Samples are indexed first and loaded one at a time.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "model/grasp_rectangle.h"

namespace nasgrasp {

struct GraspSampleRef {
  std::string format;  ///< cornell, jacquard, sim
  std::string id;      ///< unique within the dataset, e.g. pcd0100 or 3_<object>
  std::string object;  ///< what object-wise splits group by
  std::string rgb_path, depth_path, grasps_path, mask_path;
  std::string attempts_path;  ///< sim: every candidate and its outcome; empty when absent
};

struct GraspSample {
  GraspSampleRef ref;
  cv::Mat rgb;    ///< CV_8UC3, RGB order
  cv::Mat depth;  ///< CV_32FC1 metres; holes are 0
  cv::Mat mask;   ///< CV_8UC1 object mask, empty when the format has none
  std::vector<GraspRectangle> positives;
  std::vector<GraspRectangle> failures;  ///< failed or rejected candidates (sim datasets), else empty
  int skipped_rectangles = 0;  ///< rectangles with NaN or degenerate corners
};

/// "cornell:DIR", "jacquard:DIR" or "sim:DIR". `depth_kind`: perfect or stereo (Jacquard/sim).
/// Samples are sorted by id. @throws std::runtime_error naming the folder when it holds none,
/// std::invalid_argument for an unknown format.
std::vector<GraspSampleRef> IndexDataset(const std::string& spec, const std::string& depth_kind = "");

/// @throws std::runtime_error naming the file that cannot be read.
/// The sample's images and positives; its failures too (sim datasets) when `with_failures`
/// (what the success-rate labels need: reading them costs a parse of _attempts.csv).
GraspSample LoadSample(const GraspSampleRef& ref, bool with_failures = false);

/// Cornell rectangles: 4 lines "x y" per rectangle (CRLF tolerated), the first two corners
/// spanning the opening. Rectangles with a NaN or a degenerate side are skipped and counted.
std::vector<GraspRectangle> ReadCornellRectangles(const std::string& path, int* skipped = nullptr);

/// One row of a simulated scene's `_attempts.csv`: the candidate, its outcome (`success` or
/// `failure`) and reason (`none` for a failure: not executed, the finger check rejected it).
struct AttemptRow {
  GraspRectangle grasp;
  std::string outcome, reason;
  bool executed() const { return !(outcome == "failure" && reason == "none"); }
};
/// Every row of an attempts file, its columns found by the header's names (the one reader of
/// the format). @throws std::runtime_error naming the file and line of a malformed row.
std::vector<AttemptRow> ReadAttempts(const std::string& path);
/// The failed candidates of an attempts file: those executed and failed, and those the finger
/// check rejected (a trial would not execute them either, so a detector ranking them first
/// wastes a rank).
std::vector<GraspRectangle> ReadAttemptFailures(const std::string& path);

/// Jacquard grasps "x;y;theta;opening;jaw" (pixels, degrees with y down): converted to the
/// project's convention (angle = -theta). Consecutive lines at the same position and angle (the
/// same grasp at several jaw sizes) are kept, as the published evaluation does.
std::vector<GraspRectangle> ReadJacquardGrasps(const std::string& path, int* skipped = nullptr);

/// Writes grasps in Jacquard's format (the inverse of ReadJacquardGrasps).
void WriteJacquardGrasps(const std::string& path, const std::vector<GraspRectangle>& grasps);

/// A Cornell point cloud (PCD v0.7 ASCII, FIELDS x y z rgb index, mm) as a depth image:
/// Euclidean range / 1000 at pixel (index % width, index / width); missing pixels 0.
cv::Mat ReadCornellPointCloud(const std::string& path, int width = 640, int height = 480);

}  // namespace nasgrasp
