// Render benchmark: render + read-back frames per second of the trial scene (UR5 + gripper +
// table + one object) at 640x480 and 224x224, against a baseline measured in the same run
// (an empty table at the same size: the fixed cost of clearing and reading back a frame); then
// the same scene with shadows, with shadows and textures, and with the whole realistic look.
// Usage: render_bench [--frames N]

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "sim/robot/grasp_executor.h"
#include "common/memory_tuning.h"
#include "sim/physics/primitive_object.h"
#include "sim/render/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;

// `sensor`: also the colour sensor's white balance and noise, as a trial applies them to its frame.
double FramesPerSecond(nasgrasp::Renderer* renderer, const nasgrasp::World& world,
                       const Eigen::Isometry3d& X_WC, int frames, const nasgrasp::Appearance& appearance = {},
                       const nasgrasp::LookConfig* sensor = nullptr) {
  nasgrasp::RgbdFrame frame;
  renderer->RenderInto(world, X_WC, &frame, appearance);  // warm-up: uploads meshes, sizes the buffers
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    renderer->RenderInto(world, X_WC, &frame, appearance);
    if (sensor != nullptr) nasgrasp::ApplyColourSensor(*sensor, i, &frame.rgb);
  }
  return frames / std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace nasgrasp;
  KeepFreedMemory();
  int frames = 100;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
  }
  World empty;
  World scene;
  Robot robot(&scene, RobotConfig{}, JointVector::Zero());
  MoveToHome(&robot, GraspSequenceConfig{});
  const BodyId object = SpawnPrimitive(&scene, DefaultPrimitive("cylinder"), 0.5, 0.0, 0.0);
  // The realistic look (sim/render/render_look.h): a wood table, a shiny printed label on the object.
  const LookConfig look = RealisticLook();
  Appearance textured;
  textured.materials[scene.table()] = look.table;
  textured.materials[object] = Material{Material::Pattern::kLabel, {0.95, 0.95, 0.95}, 0.03, 0.5, 64.0};
  // The default camera does not see the robot at home; a side view shows all of it.
  const CameraConfig camera;
  const Eigen::Isometry3d X_side =
      CameraConfig::LookAt({0.9, -0.9, 0.8}, {0.3, 0.0, 0.3}, Eigen::Vector3d::UnitZ());
  // Looking away from everything: no fragment is drawn, so this is the frame's floor cost
  // (clearing, reading back and converting the colour, mask and depth buffers).
  const Eigen::Isometry3d X_away =
      CameraConfig::LookAt({3.0, 3.0, 0.5}, {6.0, 6.0, 0.5}, Eigen::Vector3d::UnitZ());

  std::printf("%-44s %10s %10s\n", "case", "frames/s", "vs base");
  for (auto [w, h] : {std::pair{640, 480}, std::pair{224, 224}}) {
    CameraIntrinsics k;
    k.width = w;
    k.height = h;
    k.fx = k.fy = 615.0 * w / 640.0;
    k.cx = (w - 1) / 2.0;
    k.cy = (h - 1) / 2.0;
    Renderer renderer(k);
    const double base = FramesPerSecond(&renderer, empty, camera.X_WC, frames);
    const double nothing = FramesPerSecond(&renderer, empty, X_away, frames);
    const double top = FramesPerSecond(&renderer, scene, camera.X_WC, frames);
    const double side = FramesPerSecond(&renderer, scene, X_side, frames);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    std::printf("%-44s %10.1f %10.2f\n", (size + " baseline: empty table").c_str(), base, 1.0);
    std::printf("%-44s %10.1f %10.2f\n", (size + " nothing in view (clear + read back)").c_str(), nothing,
                nothing / base);
    std::printf("%-44s %10.1f %10.2f\n", (size + " trial scene, default camera").c_str(), top,
                top / base);
    std::printf("%-44s %10.1f %10.2f\n", (size + " trial scene, side view (whole UR5)").c_str(),
                side, side / base);
    // The same scene with shadows from the key light (a second, depth-only pass).
    Lighting lighting;
    lighting.shadows = true;
    renderer.set_lighting(lighting);
    const double shadowed = FramesPerSecond(&renderer, scene, camera.X_WC, frames);
    std::printf("%-44s %10.1f %10.2f   (%.2f of the default camera's)\n",
                (size + " trial scene, default camera, shadows").c_str(), shadowed, shadowed / base, shadowed / top);
    // Shadows and textures: the table's wood, a shiny printed label on the object.
    const double textures = FramesPerSecond(&renderer, scene, camera.X_WC, frames, textured);
    std::printf("%-44s %10.1f %10.2f   (%.2f of the default camera's)\n",
                (size + " trial scene, shadows + textures").c_str(), textures, textures / base, textures / top);
    // The whole realistic look, as a trial frame gets it: textures and highlights, sRGB, ambient
    // occlusion, then the colour sensor's white balance and noise.
    renderer.set_lighting(WithLook(lighting, look));
    const double realistic = FramesPerSecond(&renderer, scene, camera.X_WC, frames, textured, &look);
    renderer.set_lighting(Lighting{});
    std::printf("%-44s %10.1f %10.2f   (%.2f of the default camera's)\n",
                (size + " trial scene, shadows + realistic look").c_str(), realistic, realistic / base,
                realistic / top);
    if (w == 640) std::printf("renderer: %s\n", renderer.description().c_str());
  }
  std::printf("target: >= 60 frames/s at 640x480 for the UR5 + table + object scene; >= 100 with shadows and textures\n");
  return 0;
}
