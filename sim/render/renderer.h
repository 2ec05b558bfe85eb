#pragma once
// Off-screen RGB-D rendering of a World through EGL + OpenGL (Mesa llvmpipe on these machines):
// robot, gripper, table and objects drawn from the same shape descriptions the physics uses,
// simple lit shading, per-body colour; outputs RGB, metric depth and an instance mask.

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "sim/render/camera.h"
#include "sim/render/render_look.h"
#include "sim/physics/world.h"

namespace nasgrasp {

/// One rendered frame. Images are row-major with row 0 at the top (see camera.h).
struct RgbdFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;   ///< [H,W,3] uint8: r, g, b
  std::vector<float> depth;        ///< [H,W] float32: Z in C [m], 0 = no return
  std::vector<std::uint16_t> mask; ///< [H,W] uint16: BodyInfo::id, 0 = background
  float depth_at(int u, int v) const { return depth[static_cast<std::size_t>(v) * width + u]; }
  std::uint16_t id_at(int u, int v) const { return mask[static_cast<std::size_t>(v) * width + u]; }
};

/// Shading: colour x (ambient + head x |n.z| + key x |n . key direction| x lit), two-sided;
/// a body's Material mixes a pattern into its colour and adds highlights (sim/render/render_shaders.h).
struct Lighting {
  double ambient = 0.30, head = 0.45, key = 0.25;
  /// Towards the key light, in the camera frame C (X right, Y down, Z forward).
  Eigen::Vector3d key_direction_C{-0.3, -0.6, -0.75};
  /// Shadows from the key light (shadow mapping): the key light then shines from
  /// `key_direction_W` (towards the light, in W) instead of key_direction_C, and `lit` is 0 where
  /// a body stands between a surface and the light. Off by default (the shipped frames).
  bool shadows = false;
  Eigen::Vector3d key_direction_W{0.35, -0.25, 1.0};
  bool srgb = false;               ///< the shaded colour encoded as sRGB (LookConfig::srgb)
  double ambient_occlusion = 0.0;  ///< strength of ApplyAmbientOcclusion after the frame (0: off)
};

/// `lighting` with the look's sRGB encoding, ambient occlusion, light intensity and key light turn.
inline Lighting WithLook(Lighting lighting, const LookConfig& look) {
  lighting.srgb = look.srgb;
  lighting.ambient_occlusion = look.ambient_occlusion;
  lighting.ambient *= look.light_intensity;
  lighting.head *= look.light_intensity;
  lighting.key *= look.light_intensity;
  const Eigen::AngleAxisd turn(look.key_light_turn_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  lighting.key_direction_C = turn * lighting.key_direction_C;
  lighting.key_direction_W = turn * lighting.key_direction_W;
  return lighting;
}

/// How bodies look beyond their descriptions' colours, kept on the render side: colour overrides
/// (a table tinted per dataset scene) and transparent bodies (glass, clear plastic).
struct Appearance {
  std::map<BodyId, Eigen::Vector4f> colors;  ///< replaces every visual's colour of the body
  std::set<BodyId> transparent;              ///< drawn with the transparent material
  std::map<BodyId, Material> materials;      ///< patterns and highlights (sim/render/render_look.h); plain if absent
  /// Render-only surroundings (not in the physics): a floor 0.75 m below the table top and the
  /// room's walls 1.5 m from the workspace, so an oblique camera sees a background where there
  /// would otherwise be no return. Mask value 0 (background).
  bool room = false;
  /// The mask values of the transparent bodies (what ApplyDepthSensor takes).
  std::set<int> TransparentMaskIds() const;
};

class Renderer {
 public:
  /// Creates its own EGL context (one renderer per thread).
  /// @throws std::runtime_error when EGL/GL is unusable (see EglContext).
  explicit Renderer(const CameraIntrinsics& intrinsics);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws every body of `world` as seen from X_WC, as `appearance` says. Transparent bodies tint
  /// the colour and label the mask, but the depth is that of what lies behind them.
  RgbdFrame Render(const World& world, const Eigen::Isometry3d& X_WC, const Appearance& appearance = {});
  /// The same into an existing frame, reusing its storage (no allocation after the first call).
  void RenderInto(const World& world, const Eigen::Isometry3d& X_WC, RgbdFrame* frame,
                  const Appearance& appearance = {});

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  void set_lighting(const Lighting& lighting) { lighting_ = lighting; }
  const Lighting& lighting() const { return lighting_; }
  std::string description() const;  ///< "llvmpipe, OpenGL 4.5, EGL surfaceless"

 private:
  struct Gl;
  CameraIntrinsics intrinsics_;
  Lighting lighting_;
  std::unique_ptr<Gl> gl_;
};

/// The OpenGL projection matrix that reproduces the pinhole model of camera.h exactly (including
/// the half-pixel offset of pixel centres), for a view matrix that maps C to OpenGL's eye frame.
Eigen::Matrix4d GlProjection(const CameraIntrinsics& k);

/// Metric depth from an OpenGL depth-buffer value d in [0, 1]; 0 for the far plane (no return).
double MetricDepth(double d, double near_m, double far_m);

}  // namespace nasgrasp
