#pragma once
// Grasp rectangles in image pixels and the rectangle metric of the published results: a predicted
// grasp is correct when, for at least one ground-truth rectangle, the angle differs by less than
// 30 degrees (modulo 180) and the polygon IoU of the two rotated rectangles exceeds 0.25.
// Angle convention: as model/grasp_postprocess.h (closing line, from +u towards -v).

#include <array>
#include <vector>

#include "model/grasp_postprocess.h"

namespace nasgrasp {

struct Point2 {
  double u = 0.0, v = 0.0;
};

struct GraspRectangle {
  double u = 0.0, v = 0.0;  ///< centre [px]
  double angle_rad = 0.0;   ///< closing line, in (-pi/2, pi/2]
  double opening_px = 0.0;  ///< side along the closing line
  double jaw_px = 0.0;      ///< side across it

  /// Corners in order, the first two spanning the opening (Cornell's convention).
  std::array<Point2, 4> Corners() const;
  /// From four corners, the first two spanning the opening.
  static GraspRectangle FromCorners(const std::array<Point2, 4>& corners);
  static GraspRectangle FromPixelGrasp(const PixelGrasp& grasp);
  double Area() const { return opening_px * jaw_px; }
};

/// Area of the intersection of two convex polygons (counter-clockwise or clockwise) [px^2].
double ConvexIntersectionArea(const std::vector<Point2>& a, const std::vector<Point2>& b);

/// Exact intersection over union of two rotated rectangles.
double RectangleIoU(const GraspRectangle& a, const GraspRectangle& b);

/// Absolute angle difference modulo pi, in [0, pi/2] [rad] (89 and -89 degrees differ by 2).
double GraspAngleDifference(double a_rad, double b_rad);

struct RectangleMetric {
  double min_iou = 0.25;
  double max_angle_rad = 30.0 * 3.14159265358979323846 / 180.0;
};

/// Whether `prediction` matches any of `truths`; `best_iou` (optional) gets the largest IoU over
/// the truths, whatever their angle.
bool MatchesAny(const GraspRectangle& prediction, const std::vector<GraspRectangle>& truths,
                const RectangleMetric& metric = {}, double* best_iou = nullptr);

}  // namespace nasgrasp
