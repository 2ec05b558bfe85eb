#include "experiments/experiment_file.h"

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/config_fields.h"
#include "common/seeding.h"
#include "common/text_format.h"
#include "objects/catalogue.h"

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

// The salt of the pose draws: ItemSeed(seed, object index, kPoseSalt) is the stream the files'
// `poses: random` have always drawn from, so the shipped experiments keep their poses.
constexpr std::uint64_t kPoseSalt = 0x5DEECE66DULL - 0x94D049BB133111EBULL;

std::vector<ObjectPose> DrawPoses(const PoseDraw& draw, std::uint64_t seed, std::size_t object_index) {
  std::mt19937_64 rng(ItemSeed(seed, object_index, kPoseSalt));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ObjectPose> poses;
  for (int k = 0; k < draw.count; ++k) {
    const double x = draw.x[0] + (draw.x[1] - draw.x[0]) * unit(rng);
    const double y = draw.y[0] + (draw.y[1] - draw.y[0]) * unit(rng);
    const double yaw = draw.yaw[0] + (draw.yaw[1] - draw.yaw[0]) * unit(rng);
    poses.push_back({x, y, yaw});
  }
  return poses;
}

// An absolute path: what a run writes into its folder (experiment.yaml) must load from there too.
std::string Resolve(const fs::path& dir, const std::string& p) {
  return fs::path(p).is_absolute() ? p : fs::absolute(dir / p).lexically_normal().string();
}

// The absolute folder a `command:` detector runs in: `workdir` relative to the file's folder `dir`
// (the working folder when there is no file), or that folder itself.
std::string CommandFolder(const fs::path& dir, const std::string& workdir) {
  const fs::path folder = Resolve(dir, workdir.empty() ? "." : workdir);
  return (folder.has_filename() ? folder : folder.parent_path()).string();  // "a/b/" from "."
}

// The default name of a `command:` detector: the stem of the first argument that names a file
// in its folder `dir` (the script), else the first word.
std::string CommandName(const fs::path& dir, const std::string& command) {
  std::istringstream words(command);
  std::string first, word;
  words >> first;
  while (words >> word) {
    if (fs::exists(fs::path(Resolve(dir, word)))) return fs::path(word).stem().string();
  }
  return first.empty() ? "command" : fs::path(first).stem().string();
}

void CheckDetectors(const fs::path& dir, Experiment* ex, std::vector<std::string>* problems) {
  if (ex->detectors.empty()) {
    problems->push_back("detectors: missing (a model, torchscript or onnx file, a command or a baseline: antipodal, hint)");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < ex->detectors.size(); ++i) {
    DetectorSpec& spec = ex->detectors[i];
    const std::string where = "detectors[" + std::to_string(i) + "].";
    const int kinds = !spec.model.empty() + !spec.torchscript.empty() + !spec.onnx.empty() + !spec.command.empty() +
                      !spec.baseline.empty();
    if (kinds != 1) {
      problems->push_back(where + "model: give exactly one of `model`, `torchscript`, `onnx` (a model file), "
                          "`command` (an external detector) or `baseline` (antipodal, hint)");
    }
    if (!spec.baseline.empty() && spec.baseline != "antipodal" && spec.baseline != "hint") {
      problems->push_back(where + "baseline: unknown baseline '" + spec.baseline + "' (valid: antipodal, hint)");
    }
    for (auto [field, path] : {std::pair{"model", &spec.model}, {"torchscript", &spec.torchscript}, {"onnx", &spec.onnx}}) {
      if (path->empty()) continue;
      *path = Resolve(dir, *path);
      if (!fs::exists(*path)) problems->push_back(where + field + ": no such model file: " + *path);
    }
    if (!spec.command.empty()) {
      spec.workdir = CommandFolder(dir, spec.workdir);
      if (!fs::is_directory(spec.workdir)) problems->push_back(where + "workdir: no such folder: " + spec.workdir);
    }
    if (spec.name.empty()) {
      if (!spec.command.empty()) spec.name = CommandName(spec.workdir, spec.command);
      else if (!spec.baseline.empty()) spec.name = spec.baseline;
      else spec.name = fs::path(spec.model + spec.torchscript + spec.onnx).stem().string();
    }
    if (!names.insert(spec.name).second) problems->push_back(where + "name: duplicate detector name '" + spec.name + "'");
  }
}

bool PossiblePose(const ObjectPose& q) {
  const double r = std::hypot(q.x, q.y);
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.yaw) && r <= 0.95 && r >= 0.2 && q.x >= -0.3 &&
         q.x <= 1.1 && std::abs(q.y) <= 0.6;
}

void CheckObjects(const fs::path& dir, Experiment* ex, std::vector<std::string>* problems) {
  if (ex->clutter && !ex->objects.empty()) {
    problems->push_back("objects: a clutter experiment draws its objects from clutter.set; remove `objects`");
  }
  if (ex->objects.empty() && !ex->clutter) problems->push_back("objects: missing (a list of objects with poses)");
  for (std::size_t i = 0; i < ex->objects.size(); ++i) {
    ExperimentObject& obj = ex->objects[i];
    const std::string where = "objects[" + std::to_string(i) + "].";
    if (!obj.name.empty()) {
      // A file is relative to the experiment file; resolving it here checks it once, in objects/.
      const std::string resolved = NamesObjectFile(obj.name) ? Resolve(dir, obj.name) : obj.name;
      try {
        ResolveObject(resolved, obj.scale, obj.mass_kg);
        obj.name = resolved;
      } catch (const std::exception& e) {
        problems->push_back(where + "name: " + e.what());
      }
    }
    if (obj.poses.draw) {
      const PoseDraw& d = *obj.poses.draw;
      if (d.count >= 1 && d.x.size() == 2 && d.y.size() == 2 && d.yaw.size() == 2) {
        obj.poses.list = DrawPoses(d, ex->seed, i);
      }
      obj.poses.draw.reset();
    }
    for (std::size_t k = 0; k < obj.poses.list.size(); ++k) {
      const ObjectPose& q = obj.poses.list[k];
      if (PossiblePose(q)) continue;
      problems->push_back(where + "poses[" + std::to_string(k) + "]: impossible pose (x, y) = (" + std::to_string(q.x) +
                          ", " + std::to_string(q.y) + "): must be on the table and 0.2 to 0.95 m from the robot base");
    }
  }
}

// The clutter set's names: folders become their mesh files (sorted), files are resolved
// against the experiment's folder; absent, the catalogue's rigid targets and distractors.
std::vector<std::string> ClutterSetNames(const fs::path& dir, const std::vector<std::string>& set,
                                         std::vector<std::string>* problems) {
  std::vector<std::string> names;
  if (set.empty()) {
    for (const auto& e : Catalogue::Default().entries()) {
      if ((e.category == "target" || e.category == "distractor") && !e.soft) names.push_back(e.name);
    }
    return names;
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    const std::string path = Resolve(dir, set[i]);
    if (!fs::is_directory(path)) {
      names.push_back(NamesObjectFile(set[i]) ? path : set[i]);
      continue;
    }
    std::vector<std::string> meshes;
    for (const auto& entry : fs::directory_iterator(path)) {
      if (IsMeshPath(entry.path().string())) meshes.push_back(entry.path().string());
    }
    std::sort(meshes.begin(), meshes.end());
    if (meshes.empty()) problems->push_back("clutter.set[" + std::to_string(i) + "]: no .obj, .stl or .ply file in " + path);
    names.insert(names.end(), meshes.begin(), meshes.end());
  }
  return names;
}

// The workspace's corners in the image, and whether they all lie in it.
bool WorkspaceInImage(const Experiment& ex, double* extent_px) {
  const ClutterSceneConfig& scene = ex.clutter->scene;
  const CameraConfig camera = ex.camera.Config();
  const double s = 0.5 * scene.workspace_m;
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (const double dx : {-s, s}) {
    for (const double dy : {-s, s}) {
      const Eigen::Vector3d p_W(scene.centre.x() + dx, scene.centre.y() + dy, 0.0);
      const Eigen::Vector2d uv = Project(camera.intrinsics, camera.X_WC.inverse() * p_W);
      u_lo = std::min(u_lo, uv.x()), u_hi = std::max(u_hi, uv.x());
      v_lo = std::min(v_lo, uv.y()), v_hi = std::max(v_hi, uv.y());
    }
  }
  *extent_px = std::max(u_hi - u_lo, v_hi - v_lo);
  return u_lo >= 0 && v_lo >= 0 && u_hi <= camera.intrinsics.width - 1 && v_hi <= camera.intrinsics.height - 1;
}

// A clutter experiment: its set loads and is rigid, the workspace is on the table within reach
// and in view, every network's crop covers it, and the objects can fit it.
void CheckClutter(const fs::path& dir, Experiment* ex, std::vector<std::string>* problems) {
  ExperimentClutter& c = *ex->clutter;
  c.set = ClutterSetNames(dir, c.set, problems);
  double smallest_m2 = 1e9;
  for (std::size_t i = 0; i < c.set.size(); ++i) {
    try {
      const ObjectSpec spec = ResolveObject(c.set[i], 0.0, 0.0);
      if (!spec.rigid) throw std::invalid_argument("'" + c.set[i] + "' is not a rigid mesh object (clutter objects are)");
      Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
      for (const auto& part : spec.rigid->parts) {
        for (const auto& v : part->vertices) lo = lo.cwiseMin(v.head<2>().cast<double>()), hi = hi.cwiseMax(v.head<2>().cast<double>());
      }
      smallest_m2 = std::min(smallest_m2, (hi - lo).prod());
    } catch (const std::exception& e) {
      problems->push_back("clutter.set[" + std::to_string(i) + "]: " + e.what());
    }
  }
  const double s = 0.5 * c.scene.workspace_m, area = c.scene.workspace_m * c.scene.workspace_m;
  const double least = c.scene.scale.size() == 2 ? c.scene.scale[0] * c.scene.scale[0] : 1.0;
  if (!c.set.empty() && c.scene.objects * smallest_m2 * least > area) {
    problems->push_back("clutter.objects: " + std::to_string(c.scene.objects) + " objects of at least " +
                        FormatFixed(smallest_m2 * least, 4) + " m^2 each cannot fit a " + FormatFixed(area, 4) +
                        " m^2 workspace");
  }
  // An attempt's index is round x 100 + step in an int (runner/clutter/clutter_record.h).
  const long long all_rounds = static_cast<long long>(c.rounds) * c.seeds * static_cast<long long>(ex->detectors.size());
  if (all_rounds > 20000000LL) {
    problems->push_back("clutter.rounds: " + std::to_string(all_rounds) +
                        " rounds in all (rounds x seeds x detectors); at most 20000000");
  }
  bool reachable = true;
  for (const double dx : {-s, s}) {
    for (const double dy : {-s, s}) reachable = reachable && PossiblePose({c.scene.centre.x() + dx, c.scene.centre.y() + dy, 0.0});
  }
  if (!reachable) {
    problems->push_back("clutter.centre: a corner of the workspace is off the table or out of reach (0.2 to 0.95 m "
                        "from the robot base)");
  }
  double extent_px = 0.0;
  if ((ex->camera.target - ex->camera.position).norm() >= 0.05 && !WorkspaceInImage(*ex, &extent_px)) {
    problems->push_back("camera: does not see the whole clutter workspace");
  }
  for (std::size_t i = 0; i < ex->detectors.size(); ++i) {
    const DetectorSpec& d = ex->detectors[i];
    const std::string where = "detectors[" + std::to_string(i) + "].";
    if (d.baseline == "hint") problems->push_back(where + "baseline: `hint` has no hand-picked grasp in clutter");
    if (!d.baseline.empty()) continue;  // antipodal sees the whole image
    const int crop = d.is_map_file() && d.conventions.input.crop_px > 0 ? d.conventions.input.crop_px : ex->crop_size;
    if (crop + 1e-9 < extent_px) {
      problems->push_back(where + "crop: " + std::to_string(crop) + " px around the workspace centre cover less than the "
                          "workspace (" + FormatFixed(extent_px, 0) + " px): raise crop_size" +
                          (d.is_map_file() ? " (or input: {crop_px: N})" : ""));
    }
  }
}

}  // namespace

template <typename Archive>
void ExperimentObject::Serialize(Archive* a) {
  a->Visit("name", &name, NonEmpty{});
  a->Visit("scale", &scale, AtLeast{0.0});
  a->Visit("mass_kg", &mass_kg, AtLeast{0.0});
  // `poses` absent means `random`.
  const bool random =
      Archive::kReading ? !a->Has("poses") || a->IsText("poses", "random") : poses.draw.has_value();
  if (random) {
    std::string word = "random";
    a->Visit("poses", &word);
    if (!poses.draw) poses.draw.emplace();
    a->Visit("count", &poses.draw->count, AtLeast{1});
    a->Visit("x", &poses.draw->x, Interval{});
    a->Visit("y", &poses.draw->y, Interval{});
    a->Visit("yaw", &poses.draw->yaw, Interval{});
    return;
  }
  std::vector<Eigen::Vector3d> triples;  // [x, y, yaw] in m, m, rad
  for (const auto& q : poses.list) triples.emplace_back(q.x, q.y, q.yaw);
  a->Visit("poses", &triples);
  poses.list.clear();
  for (const auto& t : triples) poses.list.push_back({t.x(), t.y(), t.z()});
}

template <typename Archive>
void Experiment::Serialize(Archive* a) {
  a->Visit("name", &name);
  a->Visit("seed", &seed);
  a->Visit("crop_size", &crop_size, AtLeast{32});
  a->Visit("detectors", &detectors);
  if constexpr (Archive::kReading) {  // `detector:` is short for a list of one
    DetectorSpec one;
    a->Visit("detector", &one);
    if (a->Has("detector")) {
      a->Require(!a->Has("detectors"), "detector", "give `detector` or `detectors`, not both");
      detectors.push_back(one);
    }
  }
  a->Visit("camera", &camera);
  TrialFields fields{&trial, &pixel_grasp};
  a->Visit("trial", &fields);
  if (Archive::kReading || !objects.empty()) a->Visit("objects", &objects);
  if constexpr (Archive::kReading) {
    if (a->Has("clutter")) clutter.emplace();
  }
  if (clutter) a->Visit("clutter", &*clutter);
  a->Visit("outputs", &outputs);
}

CameraConfig ExperimentCamera::Config() const {
  CameraConfig config;
  config.intrinsics = intrinsics;
  const Eigen::Vector3d view = target - position;
  const bool overhead = view.norm() > 0 && std::abs(view.normalized().z()) > 0.95;
  config.X_WC = CameraConfig::LookAt(position, target, overhead ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ());
  return config;
}

Eigen::Isometry3d ExperimentCamera::TrueX_WC() const {
  Eigen::Isometry3d X_WC = Config().X_WC;
  const Eigen::Vector3d r = pose_error_deg * (M_PI / 180.0);
  X_WC.linear() = X_WC.linear() * (Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) *
                                   Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
  X_WC.translation() += pose_error_m;
  return X_WC;
}

int Experiment::TrialCount() const {
  if (clutter) return clutter->rounds * clutter->seeds * static_cast<int>(detectors.size());
  int n = 0;
  for (const auto& o : objects) n += static_cast<int>(o.poses.list.size());
  return n * static_cast<int>(detectors.size());
}

Experiment LoadExperiment(const std::string& path) { return ExperimentFromYaml(LoadYamlFile(path, "experiment file"), path); }

Experiment ExperimentFromYaml(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a map at the top level");
  if (root["sweep"]) {
    throw std::runtime_error(path + ": sweep: this experiment is a sweep; nasgrasp run runs each of its values "
                             "(experiments/experiment_sweep.h)");
  }
  Experiment ex;
  std::vector<std::string> problems;
  ReadFields(root, &ex, &problems);
  ex.path = path;
  if (ex.name.empty()) ex.name = fs::path(path).stem().string();
  const fs::path dir = fs::absolute(path).parent_path();
  CheckDetectors(dir, &ex, &problems);
  CheckObjects(dir, &ex, &problems);
  if (ex.clutter) CheckClutter(dir, &ex, &problems);
  if ((ex.camera.target - ex.camera.position).norm() >= 0.05) {
    try {
      ex.camera.Config().Validate();
    } catch (const std::exception& e) {
      problems.push_back(std::string("camera: ") + e.what());
    }
  }
  ThrowIfProblems(path, "experiment file", problems);
  return ex;
}

DetectorSpec ParseDetectorSpec(const std::string& text) {
  const bool file = !text.empty() && text.front() != '{' && fs::exists(text);
  YAML::Node node;
  try {
    node = file ? LoadYamlFile(text, "detector file") : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("--detector: not YAML: " + std::string(e.what()));
  }
  const std::string where = file ? text : "--detector";
  if (!node.IsMap()) throw std::runtime_error(where + ": expected a map such as {onnx: FILE.onnx, preset: ggcnn}");
  Experiment ex;
  ex.detectors.emplace_back();
  std::vector<std::string> problems;
  ReadFields(node, &ex.detectors[0], &problems);
  CheckDetectors(file ? fs::path(text).parent_path() : fs::path(), &ex, &problems);
  const std::string prefix = "detectors[0].";
  for (auto& p : problems) {
    if (p.rfind(prefix, 0) == 0) p = p.substr(prefix.size());
  }
  ThrowIfProblems(where, "detector", problems);
  return ex.detectors[0];
}

std::string ResolvedYaml(const Experiment& experiment) { return EmitYaml(WriteFields(experiment)); }

std::vector<std::string> ExperimentDifferences(const Experiment& a, const Experiment& b) { return DiffFields(a, b); }

PixelGraspConfig PixelGraspFor(const Experiment& experiment, const DetectorSpec& detector) {
  PixelGraspConfig config = experiment.pixel_grasp;
  if (detector.planner == "off") {
    config.finger_check = false;
    config.grasp_centre = "pixel";
  } else if (detector.planner == "on") {
    config.finger_check = true;
    config.grasp_centre = PixelGraspConfig{}.grasp_centre;
  }
  return config;
}

}  // namespace nasgrasp
