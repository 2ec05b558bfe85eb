#include "model/grasp_drawing.h"

#include <opencv2/imgproc.hpp>

namespace nasgrasp {

void DrawGraspRectangle(cv::Mat* image, const GraspRectangle& grasp, const cv::Scalar& bgr) {
  const auto c = grasp.Corners();
  for (int k = 0; k < 4; ++k) {
    const cv::Point2f a(static_cast<float>(c[k].u), static_cast<float>(c[k].v));
    const cv::Point2f b(static_cast<float>(c[(k + 1) % 4].u), static_cast<float>(c[(k + 1) % 4].v));
    // Corners 1-2 and 3-0 are the jaws (across the opening).
    cv::line(*image, a, b, bgr, k % 2 == 1 ? 2 : 1, cv::LINE_AA);
  }
}

}  // namespace nasgrasp
