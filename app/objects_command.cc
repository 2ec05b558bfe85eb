// `nasgrasp objects`: the object catalogue. `list` shows it, `check` drops objects on the table
// and reports whether they settle (and squeezes soft ones), `make-meshes` regenerates the project's own meshes.

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "objects/catalogue.h"
#include "sim/physics/convex_parts.h"
#include "sim/physics/mass_properties.h"
#include "sim/trial/settle_check.h"
#include "sim/trial/squeeze_check.h"
#include "common/source_root.h"

namespace nasgrasp::app {
namespace {

nlohmann::json EntryJson(const CatalogueEntry& e) {
  return {{"name", e.name},       {"category", e.category},   {"mesh", e.mesh_path},
          {"scale", e.scale},     {"mass_kg", e.mass_kg},     {"friction", e.friction},
          {"restitution", e.restitution}, {"transparent", e.transparent},
          {"color", {e.rgba[0], e.rgba[1], e.rgba[2]}},
          {"grasp", {{"x", e.grasp.p_OT.x()}, {"y", e.grasp.p_OT.y()}, {"z", e.grasp.p_OT.z()},
                     {"yaw", e.grasp.yaw}}}};
}

void List(bool json) {
  const Catalogue& catalogue = Catalogue::Default();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : catalogue.entries()) out.push_back(EntryJson(e));
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("%-12s %-11s %8s  %s\n", "name", "category", "mass_kg", "mesh");
  for (const auto& e : catalogue.entries()) {
    std::printf("%-12s %-11s %8.3f  %s\n", e.name.c_str(), e.category.c_str(), e.mass_kg,
                std::filesystem::relative(e.mesh_path, SourceRoot()).c_str());
  }
  std::printf("primitives: box, cylinder, sphere; any .obj/.stl/.ply path works too\n");
}

nlohmann::json SqueezeJson(const SqueezeReport& r) {
  return {{"force_limit_n", r.force_limit_n},     {"rest_width_m", r.rest_width_m},
          {"squeezed_width_m", r.squeezed_width_m}, {"peak_grip_force_n", r.peak_grip_force_n},
          {"compression", r.compression},         {"rest_stretch", r.rest_stretch},
          {"residual_stretch", r.residual_stretch},               {"damaged", r.damaged},
          {"outcome", r.outcome},                 {"detail", r.detail}};
}

nlohmann::json CheckOne(const ObjectSpec& spec, double squeeze_force_n) {
  const SettleReport report = CheckSettling(spec);
  nlohmann::json j{{"name", spec.name},
                   {"category", spec.category},
                   {"settled", report.settled},
                   {"settle_time_s", report.settle_time_s},
                   {"final_speed_mps", report.final_speed_mps},
                   {"sink_m", report.sink_m},
                   {"problem", report.problem}};
  if (spec.rigid) {
    std::vector<TriangleMesh> parts;
    for (const auto& p : spec.rigid->parts) parts.push_back(*p);
    const MassProperties props = ComputeMassProperties(parts);
    j["volume_m3"] = props.volume_m3;
    j["parts"] = parts.size();
    j["narrowest_width_m"] = NarrowestHorizontalWidth(*spec.rigid);
  }
  if (spec.soft && report.settled) j["squeeze"] = SqueezeJson(SqueezeSoftObject(spec, squeeze_force_n));
  return j;
}

void PrintSqueeze(const nlohmann::json& q) {
  std::printf("  squeeze at %.1f N: width %.1f -> %.1f mm (%.0f%% compressed, peak %.1f N), "
              "largest edge-length change %.1f%% at rest, %.1f%% after release%s\n",
              q["force_limit_n"].get<double>(), 1000 * q["rest_width_m"].get<double>(),
              1000 * q["squeezed_width_m"].get<double>(), 100 * q["compression"].get<double>(),
              q["peak_grip_force_n"].get<double>(), 100 * q["rest_stretch"].get<double>(),
              100 * q["residual_stretch"].get<double>(),
              q["damaged"].get<bool>()
                  ? (": DAMAGED, " + q["detail"].get<std::string>()).c_str()
                  : (", " + q["outcome"].get<std::string>()).c_str());
}

void Check(const std::string& name, const std::string& mesh, double scale, double mass,
           double squeeze_force_n, bool json) {
  std::vector<ObjectSpec> specs;
  if (!mesh.empty()) {
    specs.push_back(ResolveObject(mesh, scale, mass));
  } else if (!name.empty()) {
    specs.push_back(ResolveObject(name, scale, mass));
  } else {
    for (const auto& e : Catalogue::Default().entries()) specs.push_back(Catalogue::Default().Spec(e));
  }
  nlohmann::json out = nlohmann::json::array();
  bool all = true;
  for (const auto& spec : specs) {
    const nlohmann::json j = CheckOne(spec, squeeze_force_n);
    all = all && j["settled"].get<bool>();
    if (!json) {
      std::printf("%-12s %-10s %s (settled after %.2f s, sink %.2f mm)%s%s\n", spec.name.c_str(),
                  spec.category.c_str(), j["settled"].get<bool>() ? "ok  " : "FAIL",
                  j["settle_time_s"].get<double>(), 1000 * j["sink_m"].get<double>(),
                  j["problem"].get<std::string>().empty() ? "" : ": ",
                  j["problem"].get<std::string>().c_str());
      if (j.contains("squeeze")) PrintSqueeze(j["squeeze"]);
    }
    out.push_back(j);
  }
  if (json) std::cout << (out.size() == 1 ? out[0] : out).dump(2) << "\n";
  if (!all) ExitCode() = 1;
}

void MakeMeshes(const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  for (const auto& name : ProceduralShapeNames()) {
    const auto parts = MakeShapeParts(name);
    const std::string path = out_dir + "/" + name + ".obj";
    WriteObjParts(path, parts);
    std::cout << "wrote " << path << " (" << parts.size() << " convex parts)\n";
  }
}

}  // namespace

void RegisterObjectsCommand(CLI::App* app) {
  auto* cmd = app->add_subcommand("objects", "The object catalogue: list, check, make-meshes");
  cmd->require_subcommand(1);

  auto list_json = std::make_shared<bool>(false);
  auto* list = cmd->add_subcommand("list", "List the catalogue");
  list->add_flag("--json", *list_json, "Print JSON");
  list->callback([list_json] { List(*list_json); });

  struct CheckFlags {
    std::string name, mesh;
    double scale = 0.0, mass = 0.0, force = 10.0;
    bool json = false;
  };
  auto flags = std::make_shared<CheckFlags>();
  auto* check = cmd->add_subcommand(
      "check", "Drop objects on the table and check that they settle (all when no name is given)");
  check->add_option("name", flags->name, "A catalogue or primitive name");
  check->add_option("--mesh", flags->mesh, "An OBJ/STL/PLY file instead");
  check->add_option("--scale", flags->scale, "Mesh scale (uniform)");
  check->add_option("--mass", flags->mass, "Mass [kg]");
  check->add_option("--force", flags->force,
                    "Soft objects: grip force limit of the squeeze [N]")->capture_default_str();
  check->add_flag("--json", flags->json, "Print JSON");
  check->callback([flags] {
    Check(flags->name, flags->mesh, flags->scale, flags->mass, flags->force, flags->json);
  });

  auto out = std::make_shared<std::string>(DataPath("objects/meshes"));
  auto* make = cmd->add_subcommand("make-meshes", "Regenerate the project's procedural meshes");
  make->add_option("--out", *out, "Output folder")->capture_default_str();
  make->callback([out] { MakeMeshes(*out); });
}

}  // namespace nasgrasp::app
