// `nasgrasp grasp`: one scripted grasp trial on a primitive object, printed as JSON or text.

#include <iostream>
#include <nlohmann/json.hpp>

#include "app/arg_parsing.h"
#include "app/commands.h"
#include "app/object_flags.h"
#include "sim/trial/single_trial.h"

namespace nasgrasp::app {
namespace {

struct GraspFlags {
  std::string object = "box";
  std::string size;
  double mass_kg = 0.0;
  double scale = 0.0;
  std::string object_pose = "0.5,0,0";
  std::string pose_noise = "0,0";
  std::string grasp;
  std::uint64_t seed = 0;
  double force_n = 40.0;
  double lift_m = 0.20;
  double hold_s = 1.0;
  double shake_m = 0.0;
  bool json = false;
};

nlohmann::json ToJson(const TrialResult& trial, const GraspFlags& flags) {
  const GraspResult& g = trial.grasp;
  nlohmann::json out;
  out["outcome"] = g.success ? "success" : "failure";
  out["reason"] = ReasonName(g.reason);
  out["detail"] = g.detail;
  out["lift_height_m"] = g.lift_height_m;
  out["max_grip_force_n"] = g.max_grip_force_n;
  out["sim_time_s"] = g.sim_time_s;
  out["final_opening_m"] = g.final_opening_m;
  out["steps"] = g.steps;
  out["object"] = flags.object;
  out["object_rest_xyz_m"] = {trial.p_WO_rest.x(), trial.p_WO_rest.y(), trial.p_WO_rest.z()};
  out["object_rest_yaw_rad"] = trial.object_yaw_rest;
  out["object_final_xyz_m"] = {trial.p_WO_final.x(), trial.p_WO_final.y(), trial.p_WO_final.z()};
  out["object_final_tilt_rad"] = trial.object_tilt_final_rad;
  out["grasp"] = {trial.command.p_WT.x(), trial.command.p_WT.y(), trial.command.p_WT.z(),
                  trial.command.yaw, trial.command.width_m};
  out["seed"] = flags.seed;
  return out;
}

void Run(const GraspFlags& flags) {
  const ObjectSpec object = ObjectFromFlags(flags.object, flags.size, flags.scale, flags.mass_kg);
  const auto pose = ParseNumberList("--object-pose", flags.object_pose, 3, "X,Y,YAW (m, m, rad)");
  const auto noise = ParseNumberList("--pose-noise", flags.pose_noise, 2, "SIGMA_XY,SIGMA_YAW");

  TrialConfig config;
  config.robot.gripper.force_limit_n = flags.force_n;
  config.sequence.lift_height_m = flags.lift_m;
  config.sequence.hold_time_s = flags.hold_s;
  config.sequence.shake_amplitude_m = flags.shake_m;

  ObjectPlacement placement;
  placement.x = pose[0];
  placement.y = pose[1];
  placement.yaw = pose[2];
  placement.noise_xy_m = noise[0];
  placement.noise_yaw_rad = noise[1];
  placement.seed = flags.seed;

  std::optional<GraspCommand> command;
  if (!flags.grasp.empty()) {
    const auto grasp = ParseNumberList("--grasp", flags.grasp, 5, "X,Y,Z,YAW,WIDTH (m, rad)");
    command = GraspCommand{Eigen::Vector3d(grasp[0], grasp[1], grasp[2]), grasp[3], grasp[4]};
  }
  const TrialResult trial = RunTrial(config, object, placement, command);
  const nlohmann::json out = ToJson(trial, flags);
  if (flags.json) {
    std::cout << out.dump() << "\n";
  } else {
    std::cout << out["outcome"].get<std::string>() << " (" << out["reason"].get<std::string>()
              << "): " << trial.grasp.detail << "\n"
              << "lift " << trial.grasp.lift_height_m << " m, peak grip force "
              << trial.grasp.max_grip_force_n << " N, " << trial.grasp.sim_time_s
              << " s simulated\n";
  }
}

}  // namespace

void RegisterGraspCommand(CLI::App* app) {
  auto flags = std::make_shared<GraspFlags>();
  auto* cmd = app->add_subcommand("grasp", "Run one scripted top-down grasp trial");
  cmd->add_option("--object", flags->object,
                  "Object: box, cylinder, sphere, a catalogue name (`nasgrasp objects list`) or "
                  "an .obj/.stl/.ply file")
      ->capture_default_str();
  cmd->add_option("--size", flags->size,
                  "Primitive size [m]: S, or D,H (cylinder), or X,Y,Z (box); default per object");
  cmd->add_option("--mass", flags->mass_kg, "Object mass [kg]; default per object");
  cmd->add_option("--scale", flags->scale, "Mesh scale (uniform); default per object");
  cmd->add_option("--object-pose", flags->object_pose, "Object placement X,Y,YAW [m, m, rad]")
      ->capture_default_str();
  cmd->add_option("--pose-noise", flags->pose_noise,
                  "Gaussian placement noise SIGMA_XY,SIGMA_YAW [m, rad], drawn from --seed")
      ->capture_default_str();
  cmd->add_option("--grasp", flags->grasp,
                  "Grasp X,Y,Z,YAW,WIDTH: TCP (centre between the pads) [m], yaw of the closing "
                  "direction from X of W [rad], opening [m]; default: the object's hand-picked "
                  "grasp at its settled pose");
  cmd->add_option("--seed", flags->seed, "Seed of the trial's random draws")->capture_default_str();
  cmd->add_option("--force", flags->force_n, "Grip force limit per pad [N], (0, 250]")
      ->capture_default_str();
  cmd->add_option("--lift", flags->lift_m, "Lift height [m]")->capture_default_str();
  cmd->add_option("--hold", flags->hold_s, "Hold time [s]")->capture_default_str();
  cmd->add_option("--shake", flags->shake_m, "Shake amplitude during the hold [m], 0 = none")
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags] { Run(*flags); });
}

}  // namespace nasgrasp::app
