#pragma once
// How rendered frames look beyond geometry and the three lights (docs/sensor.md, "Appearance"):
// procedural surface materials (wood, paper, cloth, printed labels, stripes, checks, noise) with
// Blinn-Phong highlights, sRGB output, ambient occlusion from the depth buffer, and a colour
// sensor's white balance and noise. All off by default: the shipped frames, which the shipped
// networks were trained on, are the plain ones.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "common/field_checks.h"

namespace nasgrasp {

/// A surface's material. The pattern is computed in the shape's own frame in metres, so it moves
/// with the body; it mixes the shape's colour with `second`.
struct Material {
  enum class Pattern { kPlain, kWood, kPaper, kCloth, kLabel, kStripes, kChecks, kNoise };
  Pattern pattern = Pattern::kPlain;
  Eigen::Vector3d second{0.2, 0.2, 0.2};  ///< the pattern's other colour, RGB in [0, 1] as `color`
  double scale_m = 0.02;    ///< the pattern's period (stripes, checks, wood rings, label band)
  double specular = 0.0;    ///< weight of the Blinn-Phong highlights (0: matte)
  double shininess = 32.0;  ///< their exponent

  template <typename Archive>
  void Serialize(Archive* a) {
    a->VisitEnum("pattern", &pattern,
                 {{Pattern::kPlain, "plain"}, {Pattern::kWood, "wood"}, {Pattern::kPaper, "paper"},
                  {Pattern::kCloth, "cloth"}, {Pattern::kLabel, "label"}, {Pattern::kStripes, "stripes"},
                  {Pattern::kChecks, "checks"}, {Pattern::kNoise, "noise"}});
    a->Visit("second", &second);
    a->Visit("scale_m", &scale_m, InRange{0.001, 1.0});
    a->Visit("specular", &specular, InRange{0.0, 1.0});
    a->Visit("shininess", &shininess, InRange{1.0, 512.0});
  }
};

/// Which renderer drew a look's pixels, bumped whenever they change for the same look and seed,
/// so that a textured dataset never mixes scenes from two (runner/dataset/dataset_generator.h).
/// 1: the first; 2: 4 shadow taps instead of 9, the ambient occlusion's neighbourhood divided at
/// a quarter of the resolution, sRGB encoded as the pixels are stored; 3: one shadow tap, the
/// occlusion's neighbourhood from 4 x 4 block sums, the colour sensor's noise from a quantile
/// table.
constexpr int kLookVersion = 3;

/// The look of every frame of an experiment (`camera.look`, fixed per experiment) or of a
/// `nasgrasp render`.
struct LookConfig {
  bool textures = false;  ///< objects drawn with their catalogue materials, the table with `table`
  Material table{Material::Pattern::kWood, {0.33, 0.22, 0.13}, 0.012, 0.0, 24.0};
  bool srgb = false;               ///< encode the shaded linear colour as sRGB
  double ambient_occlusion = 0.0;  ///< darkening where the depth dips below its surroundings (0: off)
  /// Colour sensor: per-channel gains (white balance) and Gaussian noise [8-bit levels].
  Eigen::Vector3d white_balance{1.0, 1.0, 1.0};
  double colour_noise = 0.0;
  /// Scales the ambient, head and key lights together: a dimmer (< 1) or brighter room. The
  /// depth image does not change.
  double light_intensity = 1.0;
  /// The key light turned about the vertical by this [deg]: a lamp or window elsewhere around the
  /// workspace. The unshadowed key light, given in the camera frame, turns about the optical
  /// axis (the vertical for the overhead camera); with shadows it turns about Z of W. The depth
  /// image does not change.
  double key_light_turn_deg = 0.0;
  /// Drift of the objects' own surfaces, all off (0) by default: their catalogue colours, and
  /// their materials when `textures` is on.
  /// - object_hue_turn_deg: every object's colour (and its pattern's second colour) turned this
  ///   far round the hue circle, its saturation and value kept: the same part made in another
  ///   colour. A grey object does not change.
  /// - object_print_contrast: every object carries a print (its catalogue pattern with
  ///   `textures`, else stripes across it, 2 cm apart) whose ink darkens its colour by this
  ///   fraction (1: black ink): a new decal or label.
  /// - object_gloss: the share of light every object reflects specularly (a coated, polished or
  ///   wet surface), as the weight of an energy-normalised Blinn-Phong highlight: (e + 8) / 8
  ///   times the share at exponent e, and never below the object's own. At 1 a surface facing
  ///   the camera saturates; with camera.noise.highlight_hole_probability those saturated
  ///   highlights also return no depth, as a stereo sensor's.
  double object_hue_turn_deg = 0.0;
  double object_print_contrast = 0.0;
  double object_gloss = 0.0;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("textures", &textures);
    a->Visit("table", &table);
    a->Visit("srgb", &srgb);
    a->Visit("ambient_occlusion", &ambient_occlusion, InRange{0.0, 1.0});
    a->Visit("white_balance", &white_balance);
    a->Require(white_balance.minCoeff() > 0.0 && white_balance.maxCoeff() <= 4.0, "white_balance",
               "each gain must be in (0, 4]");
    a->Visit("colour_noise", &colour_noise, InRange{0.0, 50.0});
    a->Visit("light_intensity", &light_intensity, InRange{0.05, 4.0});
    if (Archive::kReading || key_light_turn_deg != 0.0) {  // written when used: older runs compare equal
      a->Visit("key_light_turn_deg", &key_light_turn_deg, InRange{-180.0, 180.0});
    }
    if (Archive::kReading || object_hue_turn_deg != 0.0) {
      a->Visit("object_hue_turn_deg", &object_hue_turn_deg, InRange{-180.0, 180.0});
    }
    if (Archive::kReading || object_print_contrast != 0.0) {
      a->Visit("object_print_contrast", &object_print_contrast, InRange{0.0, 1.0});
    }
    if (Archive::kReading || object_gloss != 0.0) a->Visit("object_gloss", &object_gloss, InRange{0.0, 1.0});
  }
  /// Whether any object_* drift is on.
  bool DriftsObjects() const {
    return object_hue_turn_deg != 0.0 || object_print_contrast > 0.0 || object_gloss > 0.0;
  }
  bool operator==(const LookConfig& o) const;
  bool IsPlain() const { return *this == LookConfig{}; }
};

/// The look `nasgrasp render --look realistic` and the README's strips use: textures, sRGB,
/// ambient occlusion 0.35, colour noise 2 levels.
LookConfig RealisticLook();

/// `rgb` (each in [0, 1]) turned `degrees` round the HSV hue circle, saturation and value kept.
Eigen::Vector3d TurnHue(const Eigen::Vector3d& rgb, double degrees);

/// An object's colour and material under the look's object_* drift: `rgba` hue-turned, and
/// `material` (the object's own, or a plain one) given the print and the gloss.
void DriftObjectSurface(const LookConfig& look, Eigen::Vector4f* rgba, Material* material);

/// The appearance distribution the dataset generator draws from (`dataset generate --textures`),
/// one draw per scene, from `seed` only: the table's material (wood, cloth, paper, checks, noise
/// or plain), sRGB, ambient occlusion in [0, 0.5], white balance gains in [0.9, 1.1], colour
/// noise in [0, 4] levels; and one material per object (any pattern, a random second colour,
/// period 5-40 mm, highlights on half of them).
struct DrawnLook {
  LookConfig look;
  bool shadows = false;  ///< half the scenes
  std::vector<Material> objects;
};
DrawnLook DrawLook(std::uint64_t seed, int object_count);

/// Darkens `rgb` ([h,w,3]) where the depth ([h,w] m, 0 = no return) lies behind its
/// neighbourhood's (a Gaussian of about 1.5 cm at the frame's median depth; a dip of 6 cm or
/// more darkens by `strength`): the table beside an
/// object's foot, inside a cup. Depth-buffer unsharp masking (Luft, Colditz and Deussen 2006).
void ApplyAmbientOcclusion(double strength, double fx_px, int w, int h, const std::vector<float>& depth,
                           std::vector<std::uint8_t>* rgb);

/// The colour sensor: `rgb` scaled by the white-balance gains, plus Gaussian noise drawn from
/// `seed` only (a table of 4,096 normal quantiles, indexed by SplitMix64's bits).
void ApplyColourSensor(const LookConfig& look, std::uint64_t seed, std::vector<std::uint8_t>* rgb);

}  // namespace nasgrasp
