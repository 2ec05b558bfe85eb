// The objects' appearance drift as a trial renders it (AddLookMaterials with the look's object_*
// fields): off, the frame is the plain one byte for byte; a hue turn recolours the object's pixels
// and nothing else; a print puts dark stripes on it; gloss saturates the top that faces the camera,
// and the depth sensor's highlight holes then take that top's depth away.

#include <gtest/gtest.h>

#include "sim/physics/primitive_object.h"
#include "sim/render/camera.h"
#include "sim/render/depth_sensor.h"
#include "sim/render/renderer.h"
#include "sim/trial/scene_object.h"

namespace nasgrasp {
namespace {

struct Scene {
  World world;
  ObjectSpec spec;
  PlacedObject placed;
  Scene() {
    spec.name = "cylinder";
    spec.primitive = DefaultPrimitive("cylinder");
    placed = PlaceObject(&world, spec, 0.5, 0.0, 0.0);
  }
};

RgbdFrame RenderWith(const Scene& scene, const LookConfig& look) {
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  renderer.set_lighting(WithLook(Lighting{}, look));
  Appearance appearance;
  AddLookMaterials(look, scene.world, scene.placed, scene.spec, &appearance);
  return renderer.Render(scene.world, camera.X_WC, appearance);
}

Eigen::Vector3d Pixel(const RgbdFrame& f, std::size_t i) {
  return Eigen::Vector3d(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
}

TEST(ObjectDriftLookTest, OffIsThePlainFrameAndAHueTurnRecoloursOnlyTheObject) {
  const Scene scene;
  const int id = scene.placed.body_ids.front().value;
  const RgbdFrame plain = RenderWith(scene, LookConfig{});
  LookConfig off;
  off.object_hue_turn_deg = 0.0;
  EXPECT_EQ(RenderWith(scene, off).rgb, plain.rgb);
  LookConfig turned;
  turned.object_hue_turn_deg = 120.0;
  const RgbdFrame recoloured = RenderWith(scene, turned);
  EXPECT_EQ(recoloured.depth, plain.depth);
  int object_pixels = 0;
  for (std::size_t i = 0; i < plain.depth.size(); ++i) {
    const Eigen::Vector3d before = Pixel(plain, i), after = Pixel(recoloured, i);
    if (plain.mask[i] != id) {
      ASSERT_EQ(after, before) << "pixel " << i << " is not the object's";
      continue;
    }
    // Shading scales a colour's channels alike, which commutes with a hue turn: each object
    // pixel is its plain self turned, to the 8-bit rounding.
    ASSERT_LE((after - TurnHue(before, 120.0)).cwiseAbs().maxCoeff(), 1.5) << "pixel " << i;
    ++object_pixels;
  }
  EXPECT_GT(object_pixels, 500);
}

TEST(ObjectDriftLookTest, APrintDarkensStripesAndGlossTakesTheHighlightsDepth) {
  const Scene scene;
  const int id = scene.placed.body_ids.front().value;
  const RgbdFrame plain = RenderWith(scene, LookConfig{});
  LookConfig printed;
  printed.object_print_contrast = 1.0;
  const RgbdFrame striped = RenderWith(scene, printed);
  int object_pixels = 0, black = 0, as_plain = 0;
  for (std::size_t i = 0; i < plain.depth.size(); ++i) {
    if (plain.mask[i] != id) continue;
    ++object_pixels;
    black += Pixel(striped, i).maxCoeff() <= 1.0 ? 1 : 0;
    as_plain += Pixel(striped, i) == Pixel(plain, i) ? 1 : 0;
  }
  // Stripes of 1 cm every 2 cm: about half the object in black ink, the rest as it was.
  EXPECT_GT(black, object_pixels / 3);
  EXPECT_GT(as_plain, object_pixels / 3);

  LookConfig glossy;
  glossy.object_gloss = 1.0;
  RgbdFrame shiny = RenderWith(scene, glossy);
  auto saturated = [&](const RgbdFrame& f) {
    int n = 0;
    for (std::size_t i = 0; i < f.depth.size(); ++i) n += f.mask[i] == id && Pixel(f, i).minCoeff() >= 250.0;
    return n;
  };
  EXPECT_EQ(saturated(plain), 0);
  const int highlights = saturated(shiny);
  EXPECT_GT(highlights, object_pixels / 4);  // the flat top faces the camera
  DepthSensorConfig sensor;
  sensor.enabled = true;
  sensor.sigma_base_m = sensor.sigma_per_m2 = 0.0;
  sensor.edge_hole_probability = sensor.invalid_fraction = 0.0;
  sensor.highlight_hole_probability = 1.0;
  RgbdFrame sensed_plain = plain;
  ApplyDepthSensor(sensor, 3, {}, &sensed_plain);
  EXPECT_EQ(sensed_plain.depth, plain.depth);
  ApplyDepthSensor(sensor, 3, {}, &shiny);
  int holes = 0;
  for (std::size_t i = 0; i < shiny.depth.size(); ++i) holes += shiny.depth[i] == 0.0f && plain.depth[i] > 0.0f;
  EXPECT_EQ(holes, highlights);
}

}  // namespace
}  // namespace nasgrasp
