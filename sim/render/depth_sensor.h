#pragma once
// A depth-sensor model for rendered frames, off by default: depth-dependent Gaussian noise, holes
// along steep edges, randomly invalid pixels, and what transparent surfaces return; optionally a
// structured-light sensor's own artefacts (a Kinect v1's: depth in disparity steps, no return in
// the projector's shadow beside near edges) and holes filled afterwards as the Cornell depth
// images were (docs/sensor.md).

#include <cstdint>
#include <set>
#include <vector>

#include "common/field_checks.h"
#include "sim/render/renderer.h"

namespace nasgrasp {

struct DepthSensorConfig {
  bool enabled = false;
  double sigma_base_m = 0.001;       ///< noise standard deviation at zero range [m]
  double sigma_per_m2 = 0.002;       ///< extra standard deviation per squared metre of depth
  /// The noise is white (0) or blurred over this many pixels (a Gaussian's sigma) and scaled back
  /// to the same standard deviation, as a sensor that matches image windows smooths it.
  double noise_correlation_px = 0.0;
  double edge_jump_m = 0.01;         ///< a 4-neighbour this much nearer or farther = steep edge
  double edge_hole_probability = 0.5;  ///< chance that a steep-edge pixel returns nothing
  double invalid_fraction = 0.002;   ///< chance that any pixel returns nothing
  enum class Transparent { kBehind, kHoles };
  Transparent transparent = Transparent::kHoles;  ///< what a transparent surface returns
  /// Projector-camera baseline along +X of C [m] (Kinect v1: 0.075): surfaces the projector
  /// cannot see from there, beside the left of near edges, return nothing. 0 = no projector.
  double projector_baseline_m = 0.0;
  /// Depth quantised to steps of this many pixels of disparity (Kinect v1: 1/8) at the
  /// sensor's focal length `disparity_focal_px` and the projector baseline. 0 = no steps.
  double disparity_step_px = 0.0;
  double disparity_focal_px = 580.0;  ///< the depth sensor's own focal length [px] (Kinect v1 IR: ~580)
  bool filled = false;  ///< holes inpainted at the end (OpenCV Navier-Stokes), as the Cornell files
  /// Surfaces a sensor sees badly return nothing with these probabilities (all 0 by default):
  /// seen more than steep_angle_deg from head-on (the angle between the surface normal, from the
  /// depth's gradient, and the viewing ray), dark (RGB luminance below dark_level, of 255), and
  /// specular highlights (every channel at or above highlight_level).
  double steep_angle_deg = 75.0;
  double steep_hole_probability = 0.0;
  double dark_level = 30.0;
  double dark_hole_probability = 0.0;
  double highlight_level = 250.0;
  double highlight_hole_probability = 0.0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled);
    a->Visit("sigma_base_m", &sigma_base_m, AtLeast{0.0});
    a->Visit("sigma_per_m2", &sigma_per_m2, AtLeast{0.0});
    a->Visit("noise_correlation_px", &noise_correlation_px, InRange{0.0, 50.0});
    a->Visit("edge_jump_m", &edge_jump_m, Positive{});
    a->Visit("edge_hole_probability", &edge_hole_probability, InRange{0.0, 1.0});
    a->Visit("invalid_fraction", &invalid_fraction, InRange{0.0, 1.0});
    a->VisitEnum("transparent", &transparent, {{Transparent::kHoles, "holes"}, {Transparent::kBehind, "behind"}});
    a->Visit("projector_baseline_m", &projector_baseline_m, InRange{0.0, 0.5});
    a->Visit("disparity_step_px", &disparity_step_px, InRange{0.0, 2.0});
    a->Require(disparity_step_px == 0.0 || projector_baseline_m > 0.0, "disparity_step_px",
               "needs projector_baseline_m > 0 (disparity = focal x baseline / depth)");
    a->Visit("disparity_focal_px", &disparity_focal_px, Positive{});
    a->Visit("filled", &filled);
    a->Visit("steep_angle_deg", &steep_angle_deg, InRange{0.0, 90.0});
    a->Visit("steep_hole_probability", &steep_hole_probability, InRange{0.0, 1.0});
    a->Visit("dark_level", &dark_level, InRange{0.0, 255.0});
    a->Visit("dark_hole_probability", &dark_hole_probability, InRange{0.0, 1.0});
    a->Visit("highlight_level", &highlight_level, InRange{0.0, 255.0});
    a->Visit("highlight_hole_probability", &highlight_hole_probability, InRange{0.0, 1.0});
  }
  /// A Kinect v1-like structured-light sensor: 7.5 cm baseline, 1/8 px disparity steps at 580 px,
  /// noise 1 mm + 2.5 mm/m^2 x z^2 correlated over 4 px; holes filled when `filled`.
  static DepthSensorConfig KinectV1(bool filled);
};

/// Applies the model to `frame` in place; draws its randomness from `seed` only. Pixels whose mask
/// id is in `transparent_ids` return holes (kHoles) or keep the depth behind them (kBehind) even
/// when the rest of the model is off. `fx_px`: the frame's focal length, which the projector
/// shadows need. @throws std::invalid_argument when they are asked for without it.
void ApplyDepthSensor(const DepthSensorConfig& config, std::uint64_t seed,
                      const std::set<int>& transparent_ids, RgbdFrame* frame, double fx_px = 0.0);

/// A robot self filter: every pixel whose mask value is in `body_ids` (the arm's and the
/// gripper's bodies) returns nothing, as a pipeline that knows the arm's pose removes it.
void ApplySelfFilter(const std::set<int>& body_ids, RgbdFrame* frame);

/// The pixels of `depth` ([h,w] metres, 0 = no return) that a projector `baseline_m` to the
/// camera's right (+X of C) cannot light: set to 0. A row is scanned from the projector's side; a
/// pixel whose projector column is not left of the nearest one seen so far is in shadow.
void ApplyProjectorShadows(double fx_px, double baseline_m, int w, int h, std::vector<float>* depth);

}  // namespace nasgrasp
