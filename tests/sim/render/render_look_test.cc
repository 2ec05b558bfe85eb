// The look of rendered frames (sim/render/render_look.h): materials put patterns on surfaces that move
// with them and highlights on shiny ones; sRGB output reads the colours as sRGB and encodes the
// shading; ambient occlusion darkens the table at an object's foot and nowhere far from it; the
// colour sensor is seeded; and the default look leaves the shipped frames exactly as they were.

#include "sim/render/render_look.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/config_fields.h"
#include "sim/physics/primitive_object.h"
#include "sim/render/renderer.h"

namespace nasgrasp {
namespace {

// Mean and standard deviation of the red channel over the pixels of body `id` in a window.
std::pair<double, double> RedStats(const RgbdFrame& f, int id, int u0, int v0, int half) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = v0 - half; v <= v0 + half; ++v) {
    for (int u = u0 - half; u <= u0 + half; ++u) {
      if (f.id_at(u, v) != id) continue;
      const double r = f.rgb[(static_cast<std::size_t>(v) * f.width + u) * 3];
      sum += r;
      sum2 += r * r;
      ++n;
    }
  }
  const double mean = sum / std::max(1, n);
  return {mean, std::sqrt(std::max(0.0, sum2 / std::max(1, n) - mean * mean))};
}

TEST(RenderLookTest, TheTableMaterialPutsAPatternOnTheTableAndTheDefaultLookChangesNothing) {
  World world;
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  const RgbdFrame plain = renderer.Render(world, camera.X_WC);
  Appearance look;
  LookConfig textures;
  textures.textures = true;
  look.materials[world.table()] = textures.table;  // wood
  const RgbdFrame wood = renderer.Render(world, camera.X_WC, look);
  EXPECT_LT(RedStats(plain, 1, 320, 240, 100).second, 1.5);  // a uniform table
  EXPECT_GT(RedStats(wood, 1, 320, 240, 100).second, 4.0);   // grain and rings
  EXPECT_EQ(wood.depth, plain.depth);
  // A plain material, no sRGB, no occlusion: the frame of the default appearance, byte for byte.
  Appearance plain_material;
  plain_material.materials[world.table()] = Material{};
  renderer.set_lighting(WithLook(Lighting{}, LookConfig{}));
  EXPECT_EQ(renderer.Render(world, camera.X_WC, plain_material).rgb, plain.rgb);
  EXPECT_TRUE(LookConfig{}.IsPlain());
  EXPECT_FALSE(textures.IsPlain());
}

// light_intensity scales the light, not the geometry: half the light gives half the shaded red
// (the frame is linear without sRGB) and the same depth.
TEST(RenderLookTest, HalfTheLightHalvesTheShadingAndLeavesTheDepth) {
  World world;
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("box"), 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  renderer.set_lighting(WithLook(Lighting{}, LookConfig{}));
  const RgbdFrame full = renderer.Render(world, camera.X_WC);
  LookConfig dim;
  dim.light_intensity = 0.5;
  EXPECT_FALSE(dim.IsPlain());
  renderer.set_lighting(WithLook(Lighting{}, dim));
  const RgbdFrame half = renderer.Render(world, camera.X_WC);
  const double bright = RedStats(full, id.value, 320, 240, 15).first;
  ASSERT_GT(bright, 40.0);
  EXPECT_NEAR(RedStats(half, id.value, 320, 240, 15).first, 0.5 * bright, 1.5);
  EXPECT_EQ(half.depth, full.depth);
}

// key_light_turn_deg moves the key light around the vertical: on a ball seen from above, the
// lit side changes from the image's left (the key light's default, -X of C) to its right, and
// the depth does not change; no turn is the default frame, byte for byte.
TEST(RenderLookTest, TurningTheKeyLightMovesTheLitSideAndLeavesTheDepth) {
  World world;
  const BodyId id = SpawnPrimitive(&world, DefaultPrimitive("sphere"), 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  renderer.set_lighting(WithLook(Lighting{}, LookConfig{}));
  const RgbdFrame plain = renderer.Render(world, camera.X_WC);
  LookConfig turned;
  turned.key_light_turn_deg = 0.0;
  EXPECT_TRUE(turned.IsPlain());
  turned.key_light_turn_deg = 180.0;
  EXPECT_FALSE(turned.IsPlain());
  renderer.set_lighting(WithLook(Lighting{}, turned));
  const RgbdFrame opposite = renderer.Render(world, camera.X_WC);
  const Eigen::Vector2d c = Project(camera.intrinsics, camera.X_WC.inverse() * Eigen::Vector3d(0.5, 0.0, 0.03));
  const int u = static_cast<int>(std::round(c.x())), v = static_cast<int>(std::round(c.y()));
  const double left = RedStats(plain, id.value, u - 20, v, 8).first, right = RedStats(plain, id.value, u + 20, v, 8).first;
  EXPECT_GT(left, right + 3.0);
  EXPECT_GT(RedStats(opposite, id.value, u + 20, v, 8).first, RedStats(opposite, id.value, u - 20, v, 8).first + 3.0);
  EXPECT_EQ(opposite.depth, plain.depth);
}

TEST(RenderLookTest, APatternMovesWithItsBody) {
  World world;
  PrimitiveObjectSpec box = DefaultPrimitive("box");
  box.size_m = Eigen::Vector3d(0.08, 0.08, 0.04);
  const BodyId id = SpawnPrimitive(&world, box, 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  Appearance look;
  look.materials[id] = Material{Material::Pattern::kChecks, {0.0, 0.0, 0.0}, 0.01, 0.0, 32.0};
  const RgbdFrame at_rest = renderer.Render(world, camera.X_WC, look);
  const auto stats = RedStats(at_rest, id.value, 320, 240, 25);
  EXPECT_GT(stats.second, 30.0);  // black and colour squares
  // Moved by exactly one check (1 cm along X of W), the image of the top is the same pattern
  // shifted by that many pixels.
  World moved_world;
  const BodyId moved = SpawnPrimitive(&moved_world, box, 0.51, 0.0, 0.0);
  look.materials.clear();
  look.materials[moved] = Material{Material::Pattern::kChecks, {0.0, 0.0, 0.0}, 0.01, 0.0, 32.0};
  const RgbdFrame shifted = renderer.Render(moved_world, camera.X_WC, look);
  const double px_per_m = camera.intrinsics.fx / (0.70 - 0.04);
  const int dv = static_cast<int>(std::lround(0.01 * px_per_m));  // image up is +X of W
  int same = 0, total = 0;
  for (int v = 230; v <= 250; ++v) {
    for (int u = 310; u <= 330; ++u) {
      ++total;
      same += std::abs(at_rest.rgb[(v * 640 + u) * 3] - shifted.rgb[((v - dv) * 640 + u) * 3]) <= 3;
    }
  }
  EXPECT_GT(same, 0.9 * total);
}

TEST(RenderLookTest, AShinyBallHasAHighlightAndSrgbEncodesTheShading) {
  World world;
  const BodyId ball = SpawnPrimitive(&world, DefaultPrimitive("sphere"), 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  auto brightest = [&](const RgbdFrame& f) {
    int best = 0;
    for (std::size_t i = 0; i < f.mask.size(); ++i) {
      if (f.mask[i] == ball.value) best = std::max(best, f.rgb[i * 3] + f.rgb[i * 3 + 1] + f.rgb[i * 3 + 2]);
    }
    return best;
  };
  Appearance matte, shiny;
  shiny.materials[ball] = Material{Material::Pattern::kPlain, {}, 0.02, 0.8, 32.0};
  EXPECT_GT(brightest(renderer.Render(world, camera.X_WC, shiny)), brightest(renderer.Render(world, camera.X_WC, matte)) + 60);
  // sRGB: a table pixel is Encode(Decode(colour) x light) of the plain one's colour x light.
  const RgbdFrame linear = renderer.Render(world, camera.X_WC);
  Lighting srgb;
  srgb.srgb = true;
  renderer.set_lighting(srgb);
  const RgbdFrame encoded = renderer.Render(world, camera.X_WC);
  const std::size_t corner = (20 * 640 + 20) * 3;
  const Eigen::Vector4f table = world.bodies()[0].visuals[0].rgba;
  const double light = linear.rgb[corner] / 255.0 / table[0];
  auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  auto encode = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  EXPECT_NEAR(encoded.rgb[corner], 255.0 * encode(decode(table[0]) * light), 2.0);
  EXPECT_EQ(encoded.depth, linear.depth);
}

TEST(RenderLookTest, AmbientOcclusionDarkensTheTableAtTheFootOfATallBoxOnly) {
  World world;
  PrimitiveObjectSpec tall = DefaultPrimitive("box");
  tall.size_m = Eigen::Vector3d(0.05, 0.05, 0.15);
  SpawnPrimitive(&world, tall, 0.5, 0.0, 0.0);
  const CameraConfig camera;
  Renderer renderer(camera.intrinsics);
  const RgbdFrame plain = renderer.Render(world, camera.X_WC);
  Lighting occluded;
  occluded.ambient_occlusion = 0.5;
  renderer.set_lighting(occluded);
  const RgbdFrame ao = renderer.Render(world, camera.X_WC);
  auto at = [&](const RgbdFrame& f, double x) {
    const Eigen::Vector2d px = Project(camera.intrinsics, camera.X_WC.inverse() * Eigen::Vector3d(x, 0.0, 0.0));
    return RedStats(f, 1, static_cast<int>(px.x()), static_cast<int>(px.y()), 2).first;
  };
  EXPECT_LT(at(ao, 0.5 + 0.03), at(plain, 0.5 + 0.03) - 8);  // 5 mm from the box's side
  EXPECT_NEAR(at(ao, 0.5 + 0.15), at(plain, 0.5 + 0.15), 1.0);  // 12.5 cm away
  EXPECT_EQ(ao.depth, plain.depth);
}

TEST(RenderLookTest, TheColourSensorIsSeededAndItsGainsScaleTheChannels) {
  std::vector<std::uint8_t> grey(3 * 1000, 100);
  LookConfig look;
  look.white_balance = Eigen::Vector3d(1.2, 1.0, 0.8);
  look.colour_noise = 3.0;
  auto a = grey, b = grey, c = grey;
  ApplyColourSensor(look, 5, &a);
  ApplyColourSensor(look, 5, &b);
  ApplyColourSensor(look, 6, &c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean[3] = {0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) mean[i % 3] += a[i] / 1000.0;
  EXPECT_NEAR(mean[0], 120.0, 0.6);
  EXPECT_NEAR(mean[1], 100.0, 0.6);
  EXPECT_NEAR(mean[2], 80.0, 0.6);
  double variance = 0.0;  // of the green channel, whose gain is 1
  for (std::size_t i = 1; i < a.size(); i += 3) variance += (a[i] - mean[1]) * (a[i] - mean[1]) / 1000.0;
  EXPECT_NEAR(std::sqrt(variance), 3.0, 0.25);  // rounding to levels adds 1/12 to the variance
  auto untouched = grey;
  ApplyColourSensor(LookConfig{}, 5, &untouched);
  EXPECT_EQ(untouched, grey);
}

TEST(RenderLookTest, TheLookReadsBackWhatItWritesAndNamesABadField) {
  LookConfig look = RealisticLook();
  look.table.pattern = Material::Pattern::kChecks;
  LookConfig back;
  std::vector<std::string> problems;
  ReadFields(WriteFields(look), &back, &problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_TRUE(back == look);
  ReadFields(YAML::Load("{table: {pattern: marble}, white_balance: [1, 0, 1]}"), &back, &problems, "camera.look.");
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("camera.look.table.pattern"), std::string::npos) << problems[0] << " / " << problems[1];
  EXPECT_NE(problems[1].find("camera.look.white_balance"), std::string::npos) << problems[1];
}

// Hue turns worked by hand in HSV: pure red turned 120 degrees is pure green, -120 pure blue,
// 60 yellow; (0.8, 0.4, 0.2) sits at 20 degrees and 180 more give its complement (0.2, 0.6, 0.8);
// a grey has no hue and stays.
TEST(RenderLookTest, HueTurnsKeepSaturationAndValue) {
  const auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-12; };
  EXPECT_TRUE(near(TurnHue({1, 0, 0}, 120.0), {0, 1, 0}));
  EXPECT_TRUE(near(TurnHue({1, 0, 0}, -120.0), {0, 0, 1}));
  EXPECT_TRUE(near(TurnHue({1, 0, 0}, 60.0), {1, 1, 0}));
  EXPECT_TRUE(near(TurnHue({0.8, 0.4, 0.2}, 180.0), {0.2, 0.6, 0.8}));
  EXPECT_TRUE(near(TurnHue({0.8, 0.4, 0.2}, 0.0), {0.8, 0.4, 0.2}));
  EXPECT_TRUE(near(TurnHue({0.8, 0.4, 0.2}, 90.0), TurnHue(TurnHue({0.8, 0.4, 0.2}, 45.0), 45.0)));
  EXPECT_TRUE(near(TurnHue({0.5, 0.5, 0.5}, 77.0), {0.5, 0.5, 0.5}));
}

// The object drift: off, a surface is left as it was; the print darkens the second colour by the
// contrast over the hue-turned colour, on a plain surface as stripes and on a patterned one in its
// own pattern; the gloss is the normalised lobe's weight, (e + 8) / 8 times the share (5 x 0.4 at
// the default exponent 32, 3 x 0.4 at 16), and never lowers an object's own highlights.
TEST(RenderLookTest, ObjectDriftRecoloursPrintsAndGlosses) {
  LookConfig look;
  EXPECT_FALSE(look.DriftsObjects());
  Eigen::Vector4f rgba(0.8f, 0.4f, 0.2f, 1.0f);
  Material plain;
  DriftObjectSurface(look, &rgba, &plain);
  EXPECT_EQ(plain.pattern, Material::Pattern::kPlain);
  EXPECT_EQ(plain.specular, 0.0);
  EXPECT_TRUE(rgba.isApprox(Eigen::Vector4f(0.8f, 0.4f, 0.2f, 1.0f)));
  look.object_hue_turn_deg = 180.0;
  look.object_print_contrast = 0.75;
  look.object_gloss = 0.4;
  EXPECT_TRUE(look.DriftsObjects());
  DriftObjectSurface(look, &rgba, &plain);
  EXPECT_TRUE(rgba.head<3>().isApprox(Eigen::Vector3f(0.2f, 0.6f, 0.8f), 1e-6f));
  EXPECT_EQ(plain.pattern, Material::Pattern::kStripes);
  EXPECT_TRUE(plain.second.isApprox(Eigen::Vector3d(0.05, 0.15, 0.2), 1e-6));
  EXPECT_DOUBLE_EQ(plain.specular, 2.0);
  Material wood{Material::Pattern::kWood, {0.1, 0.1, 0.1}, 0.02, 0.9, 16.0};
  DriftObjectSurface(look, &rgba, &wood);
  EXPECT_EQ(wood.pattern, Material::Pattern::kWood);
  EXPECT_DOUBLE_EQ(wood.specular, 1.2);
  Material shiny{Material::Pattern::kPlain, {0.1, 0.1, 0.1}, 0.02, 0.9, 32.0};
  look.object_gloss = 0.1;
  DriftObjectSurface(look, &rgba, &shiny);
  EXPECT_EQ(shiny.specular, 0.9);
  // Read back as written; left out of the file when off, so older experiments compare equal.
  LookConfig back;
  std::vector<std::string> problems;
  ReadFields(WriteFields(look), &back, &problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_TRUE(back == look);
  EXPECT_FALSE(WriteFields(LookConfig{})["object_gloss"]);
  ReadFields(YAML::Load("{object_gloss: 1.5}"), &back, &problems, "camera.look.");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("camera.look.object_gloss"), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace nasgrasp
