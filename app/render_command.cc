// `nasgrasp render`: one RGB-D frame of the trial scene (robot at home, one object settled on the
// table) from the eye-to-hand camera, written as images and JSON.

#include <iostream>

#include "app/arg_parsing.h"
#include "app/commands.h"
#include "common/config_fields.h"
#include "sim/render/depth_sensor.h"
#include "app/object_flags.h"
#include "experiments/experiment_file.h"
#include "sim/robot/grasp_executor.h"
#include "sim/physics/primitive_object.h"
#include "sim/render/render_output.h"
#include "sim/render/renderer.h"

namespace nasgrasp::app {
namespace {

struct RenderFlags {
  std::string object = "box";
  std::string size;
  double scale = 0.0;
  double mass_kg = 0.0;
  std::string object_pose = "0.5,0,0";
  std::string out;
  std::string camera_position;  // X,Y,Z looking at the object
  std::string camera_preset;
  bool noise = false;
  bool kinect = false, filled = false, room = false, shadows = false;
  bool transparent = false;
  std::string look;
  std::uint64_t seed = 0;
};

// --look: "realistic" or a YAML file of LookConfig's fields (sim/render/render_look.h).
LookConfig LookFromFlag(const std::string& text) {
  if (text.empty()) return {};
  if (text == "realistic") return RealisticLook();
  LookConfig look;
  std::vector<std::string> problems;
  ReadFields(LoadYamlFile(text, "look"), &look, &problems);
  ThrowIfProblems(text, "look", problems);
  return look;
}

void Run(const RenderFlags& flags) {
  const ObjectSpec object = ObjectFromFlags(flags.object, flags.size, flags.scale, flags.mass_kg);
  const LookConfig look = LookFromFlag(flags.look);
  const auto pose = ParseNumberList("--object-pose", flags.object_pose, 3, "X,Y,YAW (m, m, rad)");
  // The experiment file's camera rule: a preset, then --camera looking at the object.
  ExperimentCamera view;
  if (!flags.camera_preset.empty()) view.ApplyPreset(flags.camera_preset);
  if (!flags.camera_position.empty()) {
    const auto p = ParseNumberList("--camera", flags.camera_position, 3, "X,Y,Z (m)");
    view.position = Eigen::Vector3d(p[0], p[1], p[2]);
    view.target = Eigen::Vector3d(pose[0], pose[1], 0.0);
  }
  const CameraConfig camera = view.Config();
  camera.Validate();

  World world(WorldConfigFor(object, WorldConfig{}));
  Robot robot(&world, RobotConfig{}, JointVector::Zero());
  MoveToHome(&robot, GraspSequenceConfig{});
  const PlacedObject placed = PlaceObject(&world, object, pose[0], pose[1], pose[2]);
  Appearance appearance;
  appearance.room = flags.room;
  if (flags.transparent || placed.transparent) appearance.transparent.insert(placed.body_ids.front());
  AddLookMaterials(look, world, placed, object, &appearance);
  for (int k = 0; k < 48; ++k) {
    robot.CommandArm(robot.ArmPositions(), JointVector::Zero());
    if (auto problem = world.Step()) throw std::runtime_error("simulation unstable: " + *problem);
  }
  Renderer renderer(camera.intrinsics);
  Lighting lighting;
  lighting.shadows = flags.shadows;
  renderer.set_lighting(WithLook(lighting, look));
  RgbdFrame frame = renderer.Render(world, camera.X_WC, appearance);
  ApplyColourSensor(look, flags.seed, &frame.rgb);
  DepthSensorConfig sensor = flags.kinect ? DepthSensorConfig::KinectV1(flags.filled) : DepthSensorConfig{};
  sensor.enabled = flags.noise || flags.kinect;
  sensor.filled = flags.filled;
  ApplyDepthSensor(sensor, flags.seed, appearance.TransparentMaskIds(), &frame, camera.intrinsics.fx);
  WriteFrame(flags.out, frame, world, camera);
  std::cout << "wrote rgb.png, depth.tiff, depth_vis.png, mask.png, labels.json, camera.json to "
            << flags.out << " (" << renderer.description() << ")\n";
}

}  // namespace

void RegisterRenderCommand(CLI::App* app) {
  auto flags = std::make_shared<RenderFlags>();
  auto* cmd = app->add_subcommand("render", "Render one RGB-D frame of the trial scene");
  cmd->add_option("--object", flags->object,
                  "Object: box, cylinder, sphere, a catalogue name or an .obj/.stl/.ply file")
      ->capture_default_str();
  cmd->add_option("--size", flags->size, "Primitive size [m] (see `grasp --help`)");
  cmd->add_option("--scale", flags->scale, "Mesh scale (uniform)");
  cmd->add_option("--mass", flags->mass_kg, "Object mass [kg]");
  cmd->add_option("--object-pose", flags->object_pose, "Object placement X,Y,YAW [m, m, rad]")
      ->capture_default_str();
  cmd->add_option("--out", flags->out, "Output folder")->required();
  cmd->add_option("--camera", flags->camera_position,
                  "Camera position X,Y,Z [m], looking at the object (default: 0.70 m above "
                  "(0.5, 0), looking down)");
  cmd->add_option("--camera-preset", flags->camera_preset,
                  "Camera preset: overhead_d435 (the default view), cornell_kinect, oblique_d435 (sim/render/camera.h)");
  cmd->add_flag("--noise", flags->noise, "Apply the depth-sensor model (noise, edge holes)");
  cmd->add_flag("--kinect", flags->kinect,
                "A Kinect v1-like structured-light sensor: the noise, disparity steps, projector shadows");
  cmd->add_flag("--filled", flags->filled, "Inpaint the depth holes at the end (as the Cornell depth files)");
  cmd->add_flag("--shadows", flags->shadows, "Shadows from the key light (shadow mapping)");
  cmd->add_flag("--room", flags->room, "Render a floor and walls around the table (an oblique view's background)");
  cmd->add_flag("--transparent", flags->transparent, "Give the object the transparent material");
  cmd->add_option("--look", flags->look,
                  "realistic (textures, highlights, sRGB, ambient occlusion, colour noise) or a YAML file of "
                  "the look's fields (docs/sensor.md, \"Appearance\")");
  cmd->add_option("--seed", flags->seed, "Seed of the sensor noise")->capture_default_str();
  cmd->callback([flags] { Run(*flags); });
}

}  // namespace nasgrasp::app
