#include "runner/dataset/dataset_scene.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <stdexcept>

#include "common/config_fields.h"
#include "common/seeding.h"
#include "objects/catalogue.h"
#include "objects/procedural_objects.h"
#include "sim/render/render_output.h"
#include "common/source_root.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

constexpr const char* kProcedural = "procedural:";
constexpr const char* kCatalogue = "catalogue:";

struct Uniform {
  std::mt19937_64* rng;
  double operator()(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(*rng); }
  double Symmetric(double half) { return (*this)(-half, half); }
  int Below(int n) { return std::min(n - 1, static_cast<int>((*this)() * n)); }
};

std::vector<std::string> TrainingCatalogueObjects() {
  std::vector<std::string> names;
  for (const auto& e : Catalogue::Default().entries()) {
    if (!e.soft && !e.transparent && (e.category == "target" || e.category == "distractor")) names.push_back(e.name);
  }
  return names;
}

std::string ProceduralPath(const std::string& dataset_dir, const std::string& name) {
  return (fs::path(dataset_dir) / "_objects" / (name + ".yaml")).string();
}

SceneObjectRef DrawObject(const SceneDrawConfig& config, std::uint64_t seed, const std::string& dataset_dir,
                          Uniform& u) {
  SceneObjectRef ref;
  const auto catalogue = TrainingCatalogueObjects();
  if (config.include_experiment_objects && !catalogue.empty() && u() < config.catalogue_fraction) {
    ref.source = kCatalogue + catalogue[u.Below(static_cast<int>(catalogue.size()))];
    ref.scale = 1.0 + u.Symmetric(config.scale_jitter);
    return ref;
  }
  const ProceduralObject object = MakeProceduralObject(seed, u.Below(config.procedural_objects));
  ref.source = kProcedural + object.name;
  if (!fs::exists(ProceduralPath(dataset_dir, object.name))) {
    SaveProceduralObject(object, (fs::path(dataset_dir) / "_objects").string());
  }
  return ref;
}

CameraConfig DrawCamera(const SceneDrawConfig& config, Uniform& u, std::string* preset) {
  const auto names = CameraPresetNames();  // overhead_d435, cornell_kinect, oblique_d435
  const std::vector<std::string> order{"overhead_d435", "oblique_d435", "cornell_kinect"};
  double total = 0.0;
  for (double w : config.preset_weights) total += w;
  double pick = u(0.0, total);
  *preset = order.front();
  for (std::size_t i = 0; i < order.size() && i < config.preset_weights.size(); ++i) {
    if (pick < config.preset_weights[i]) {
      *preset = order[i];
      break;
    }
    pick -= config.preset_weights[i];
  }
  const CameraView view = CameraPresetView(*preset);
  CameraConfig camera;
  camera.intrinsics = view.intrinsics;
  const double j = config.camera_jitter_m, t = config.camera_target_jitter_m;
  const Eigen::Vector3d p_WC = view.position + Eigen::Vector3d(u.Symmetric(j), u.Symmetric(j), u.Symmetric(j));
  const Eigen::Vector3d p_WTarget = view.target + Eigen::Vector3d(u.Symmetric(t), u.Symmetric(t), 0.0);
  camera.X_WC = CameraConfig::LookAt(p_WC, p_WTarget, Eigen::Vector3d::UnitX());
  return camera;
}

}  // namespace

bool IsExperimentObject(const std::string& catalogue_name) {
  static std::once_flag once;
  static std::set<std::string> names;
  std::call_once(once, [] {
    for (const auto& entry : fs::directory_iterator(DataPath("experiments"))) {
      if (entry.path().extension() != ".yaml") continue;
      const YAML::Node objects = YAML::LoadFile(entry.path().string())["objects"];
      for (const auto& o : objects) {
        if (o["name"]) names.insert(o["name"].as<std::string>());
      }
    }
  });
  return names.count(catalogue_name) > 0;
}

DatasetScene DrawDatasetScene(const SceneDrawConfig& config, std::uint64_t seed, int index,
                              const std::string& dataset_dir) {
  std::mt19937_64 rng(ItemSeed(seed, static_cast<std::uint64_t>(index)));
  Uniform u{&rng};
  DatasetScene scene;
  scene.index = index;
  const bool pile = config.max_pile >= 2 && u() < config.pile_fraction;
  const int count = pile ? 2 + u.Below(config.max_pile - 1) : 1;
  const double radius = pile ? config.pile_radius_m : config.place_radius_m;
  for (int k = 0; k < count; ++k) {
    SceneObjectRef ref = DrawObject(config, seed, dataset_dir, u);
    ref.placement.x = 0.5 + u.Symmetric(radius);
    ref.placement.y = u.Symmetric(radius);
    ref.placement.yaw = u.Symmetric(M_PI);
    ref.drop_height_m = pile ? k * config.pile_drop_m : 0.0;
    scene.objects.push_back(ref);
  }
  const std::string first = scene.objects.front().source.substr(scene.objects.front().source.find(':') + 1);
  scene.folder = pile ? "pile_" + std::to_string(index) : first;
  scene.camera = DrawCamera(config, u, &scene.preset);
  const double lj = config.lighting_jitter;
  scene.lighting.ambient *= 1.0 + u.Symmetric(lj);
  scene.lighting.head *= 1.0 + u.Symmetric(lj);
  scene.lighting.key *= 1.0 + u.Symmetric(lj);
  scene.lighting.key_direction_C += Eigen::Vector3d(u.Symmetric(0.3), u.Symmetric(0.3), 0.0);
  // The table varies from dark to white (real benchmark tables are often white), slightly tinted.
  const float shade = static_cast<float>(u(0.25, 0.95));
  scene.table_rgba = Eigen::Vector4f(shade * static_cast<float>(u(0.85, 1.0)), shade * static_cast<float>(u(0.8, 1.0)),
                                     shade * static_cast<float>(u(0.7, 1.0)), 1.0f);
  scene.sensor_seed = ItemSeed(seed, static_cast<std::uint64_t>(index), 1);
  scene.candidate_seed = ItemSeed(seed, static_cast<std::uint64_t>(index), 2);
  if (config.textures) {
    DrawnLook drawn = DrawLook(ItemSeed(seed, static_cast<std::uint64_t>(index), 3), count);
    scene.look = drawn.look;
    scene.materials = drawn.objects;
    scene.lighting.shadows = drawn.shadows;
  }
  return scene;
}

std::vector<LabelledObject> ResolveSceneObjects(const DatasetScene& scene, const std::string& dataset_dir) {
  std::vector<LabelledObject> out;
  for (const SceneObjectRef& ref : scene.objects) {
    LabelledObject o;
    if (ref.source.rfind(kProcedural, 0) == 0) {
      o.spec = ProceduralObjectSpec(LoadProceduralObject(ProceduralPath(dataset_dir, ref.source.substr(11))));
    } else if (ref.source.rfind(kCatalogue, 0) == 0) {
      const std::string name = ref.source.substr(10);
      try {
        o.spec = ResolveObject(name, Catalogue::Default().Find(name)->scale * ref.scale, 0.0);
      } catch (const std::exception&) {
        o.spec = ResolveObject(name, 0.0, 0.0);  // too large once scaled
      }
    } else {
      throw std::runtime_error("scene " + std::to_string(scene.index) + ": object source '" + ref.source +
                               "' is neither procedural: nor catalogue:");
    }
    o.placement = ref.placement;
    o.drop_height_m = ref.drop_height_m;
    out.push_back(o);
  }
  return out;
}

std::string SceneJson(const DatasetScene& scene) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects) {
    objects.push_back({{"source", o.source}, {"scale", o.scale}, {"x", o.placement.x}, {"y", o.placement.y},
                       {"yaw", o.placement.yaw}, {"drop_height_m", o.drop_height_m}});
  }
  const Lighting& l = scene.lighting;
  nlohmann::json j{
      {"index", scene.index},
      {"folder", scene.folder},
      {"objects", objects},
      {"preset", scene.preset},
      {"camera", nlohmann::json::parse(CameraJson(scene.camera))},
      {"lighting", {{"ambient", l.ambient}, {"head", l.head}, {"key", l.key},
                    {"key_direction_C", {l.key_direction_C.x(), l.key_direction_C.y(), l.key_direction_C.z()}}}},
      {"table_rgba", {scene.table_rgba[0], scene.table_rgba[1], scene.table_rgba[2], scene.table_rgba[3]}},
      {"sensor_seed", scene.sensor_seed},
      {"candidate_seed", scene.candidate_seed}};
  if (!scene.look.IsPlain()) {  // through the field tables, as YAML text: written only when drawn
    nlohmann::json materials = nlohmann::json::array();
    for (const Material& m : scene.materials) materials.push_back(EmitYaml(WriteFields(m)));
    j["look"] = {{"config", EmitYaml(WriteFields(scene.look))}, {"shadows", scene.lighting.shadows},
                 {"materials", materials}};
  }
  return j.dump(2) + "\n";
}

namespace {

// A scene file's "look" block (SceneJson), through the field tables.
void ReadSceneLook(const nlohmann::json& j, DatasetScene* scene, std::string* field) {
  std::vector<std::string> problems;
  *field = "look.config";
  ReadFields(YAML::Load(j.at("config").get<std::string>()), &scene->look, &problems);
  *field = "look.shadows";
  scene->lighting.shadows = j.at("shadows").get<bool>();
  *field = "look.materials";
  for (const auto& m : j.at("materials")) {
    scene->materials.emplace_back();
    ReadFields(YAML::Load(m.get<std::string>()), &scene->materials.back(), &problems);
  }
  if (scene->materials.size() != scene->objects.size()) problems.push_back("one material per object");
  if (!problems.empty()) throw std::runtime_error(problems.front());
}

}  // namespace

DatasetScene ReadSceneJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the scene file");
  std::string field = "(the file)";
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    DatasetScene scene;
    field = "index";
    scene.index = j.at("index").get<int>();
    field = "folder";
    scene.folder = j.at("folder").get<std::string>();
    field = "objects";
    for (const auto& o : j.at("objects")) {
      SceneObjectRef ref;
      ref.source = o.at("source").get<std::string>();
      ref.scale = o.at("scale").get<double>();
      ref.placement.x = o.at("x").get<double>();
      ref.placement.y = o.at("y").get<double>();
      ref.placement.yaw = o.at("yaw").get<double>();
      ref.drop_height_m = o.at("drop_height_m").get<double>();
      scene.objects.push_back(ref);
    }
    field = "preset";
    scene.preset = j.at("preset").get<std::string>();
    field = "camera";
    scene.camera = ParseCameraJson(j.at("camera").dump(), path + " camera");
    field = "lighting";
    const auto& l = j.at("lighting");
    scene.lighting.ambient = l.at("ambient").get<double>();
    scene.lighting.head = l.at("head").get<double>();
    scene.lighting.key = l.at("key").get<double>();
    const auto d = l.at("key_direction_C").get<std::vector<double>>();
    scene.lighting.key_direction_C = Eigen::Vector3d(d.at(0), d.at(1), d.at(2));
    field = "table_rgba";
    const auto c = j.at("table_rgba").get<std::vector<float>>();
    scene.table_rgba = Eigen::Vector4f(c.at(0), c.at(1), c.at(2), c.at(3));
    field = "sensor_seed";
    scene.sensor_seed = j.at("sensor_seed").get<std::uint64_t>();
    field = "candidate_seed";
    scene.candidate_seed = j.at("candidate_seed").get<std::uint64_t>();
    if (j.contains("look")) ReadSceneLook(j.at("look"), &scene, &field);
    return scene;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": field '" + field + "': " + e.what());
  }
}

}  // namespace nasgrasp
