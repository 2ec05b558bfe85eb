#include "model/grasp_dataset.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace nasgrasp {
namespace fs = std::filesystem;
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Cornell: objects from an optional z.txt ("image_number object_id ..." per line).
std::map<std::string, std::string> CornellObjects(const fs::path& dir) {
  std::map<std::string, std::string> objects;
  std::ifstream file(dir / "z.txt");
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    int image = 0, object = 0;
    if (in >> image >> object) {
      char id[16];
      std::snprintf(id, sizeof(id), "pcd%04d", image);
      objects[id] = "object" + std::to_string(object);
    }
  }
  return objects;
}

std::vector<GraspSampleRef> IndexCornell(const fs::path& dir) {
  const auto objects = CornellObjects(dir);
  std::vector<GraspSampleRef> refs;
  for (const auto& entry : fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink)) {
    const std::string name = entry.path().filename().string();
    if (!EndsWith(name, "cpos.txt")) continue;
    const std::string id = name.substr(0, name.size() - 8);
    const fs::path folder = entry.path().parent_path();
    GraspSampleRef ref;
    ref.format = "cornell";
    ref.id = id;
    const auto found = objects.find(id);
    ref.object = found != objects.end() ? found->second : id;  // no z.txt: each image its own
    ref.grasps_path = entry.path().string();
    ref.rgb_path = (folder / (id + "r.png")).string();
    ref.depth_path = (folder / (id + "d.tiff")).string();
    if (!fs::exists(ref.depth_path) && fs::exists(folder / (id + ".txt"))) {
      ref.depth_path = (folder / (id + ".txt")).string();
    }
    refs.push_back(ref);
  }
  return refs;
}

std::vector<GraspSampleRef> IndexJacquard(const fs::path& dir, const std::string& format,
                                          const std::string& depth_kind) {
  std::vector<GraspSampleRef> refs;
  for (const auto& entry : fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink)) {
    const std::string name = entry.path().filename().string();
    // A leading dot: a temporary a killed writer left (common/atomic_file.h), not a sample.
    if (!EndsWith(name, "_grasps.txt") || name[0] == '.') continue;
    const std::string stem = name.substr(0, name.size() - 11);  // <scene>_<object>
    const fs::path folder = entry.path().parent_path();
    GraspSampleRef ref;
    ref.format = format;
    ref.id = stem;
    const auto underscore = stem.find('_');
    ref.object = underscore == std::string::npos ? folder.filename().string() : stem.substr(underscore + 1);
    ref.grasps_path = entry.path().string();
    ref.rgb_path = (folder / (stem + "_RGB.png")).string();
    ref.depth_path = (folder / (stem + "_" + depth_kind + "_depth.tiff")).string();
    ref.mask_path = (folder / (stem + "_mask.png")).string();
    const fs::path attempts = folder / (stem + "_attempts.csv");
    if (format == "sim" && fs::exists(attempts)) ref.attempts_path = attempts.string();
    refs.push_back(ref);
  }
  return refs;
}

cv::Mat ReadImage(const std::string& path, int flags, const char* what) {
  cv::Mat image = cv::imread(path, flags);
  if (image.empty()) throw std::runtime_error(path + ": cannot read the " + what + " image");
  return image;
}

}  // namespace

std::vector<GraspSampleRef> IndexDataset(const std::string& spec, const std::string& depth_kind) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument("dataset '" + spec + "': expected FORMAT:DIR with FORMAT one of cornell, jacquard, sim");
  }
  const std::string format = spec.substr(0, colon);
  const fs::path dir = spec.substr(colon + 1);
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such dataset folder");
  std::vector<GraspSampleRef> refs;
  if (format == "cornell") {
    refs = IndexCornell(dir);
  } else if (format == "jacquard" || format == "sim") {
    const std::string kind = depth_kind.empty() ? (format == "sim" ? "stereo" : "perfect") : depth_kind;
    if (kind != "perfect" && kind != "stereo") {
      throw std::invalid_argument("depth kind must be perfect or stereo (got '" + kind + "')");
    }
    refs = IndexJacquard(dir, format, kind);
  } else {
    throw std::invalid_argument("dataset format '" + format + "' unknown (valid: cornell, jacquard, sim)");
  }
  if (refs.empty()) {
    throw std::runtime_error(dir.string() + ": no " + format + " samples found (" +
                             (format == "cornell" ? "pcdXXXXcpos.txt" : "*_grasps.txt") + ")");
  }
  std::sort(refs.begin(), refs.end(),
            [](const GraspSampleRef& a, const GraspSampleRef& b) { return a.id < b.id; });
  return refs;
}

std::vector<GraspRectangle> ReadCornellRectangles(const std::string& path, int* skipped) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the rectangle file");
  std::vector<Point2> points;
  std::string line;
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream in(line);
    std::string a, b;
    if (!(in >> a >> b)) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected 'x y'");
    }
    try {
      points.push_back({std::stod(a), std::stod(b)});  // stod reads "NaN" as NaN
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": not a number: '" + line + "'");
    }
  }
  if (points.size() % 4 != 0) {
    throw std::runtime_error(path + ": " + std::to_string(points.size()) +
                             " corners, not a multiple of 4");
  }
  std::vector<GraspRectangle> rects;
  int bad = 0;
  for (std::size_t i = 0; i < points.size(); i += 4) {
    const std::array<Point2, 4> c{points[i], points[i + 1], points[i + 2], points[i + 3]};
    bool finite = true;
    for (const auto& p : c) finite = finite && std::isfinite(p.u) && std::isfinite(p.v);
    if (!finite) {
      ++bad;
      continue;
    }
    const GraspRectangle r = GraspRectangle::FromCorners(c);
    if (r.opening_px < 1e-6 || r.jaw_px < 1e-6) {
      ++bad;
      continue;
    }
    rects.push_back(r);
  }
  if (skipped != nullptr) *skipped = bad;
  return rects;
}

std::vector<GraspRectangle> ReadJacquardGrasps(const std::string& path, int* skipped) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the grasp file");
  std::vector<GraspRectangle> rects;
  std::string line;
  int line_number = 0, bad = 0;
  while (std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<double> f;
    std::istringstream in(line);
    std::string field;
    try {
      while (std::getline(in, field, ';')) f.push_back(std::stod(field));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": not a number in '" + line + "'");
    }
    if (f.size() != 5) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected x;y;theta;opening;jaw_size");
    }
    if (!std::all_of(f.begin(), f.end(), [](double x) { return std::isfinite(x); }) || f[3] <= 0 || f[4] <= 0) {
      ++bad;
      continue;
    }
    GraspRectangle r;
    r.u = f[0];
    r.v = f[1];
    r.angle_rad = std::remainder(-f[2] * M_PI / 180.0, M_PI);
    if (r.angle_rad <= -M_PI / 2) r.angle_rad += M_PI;
    r.opening_px = f[3];
    r.jaw_px = f[4];
    rects.push_back(r);
  }
  if (skipped != nullptr) *skipped = bad;
  return rects;
}

std::vector<AttemptRow> ReadAttempts(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the attempts file");
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    return fields;
  };
  std::string line;
  std::getline(file, line);
  const std::vector<std::string> header = split(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(path + ":1: no column '" + name + "' in the header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t u = column("u"), v = column("v"), angle = column("angle_rad"), opening = column("opening_px"),
                    jaw = column("jaw_px"), outcome = column("outcome"), reason = column("reason");
  const std::size_t needed = std::max({u, v, angle, opening, jaw, outcome, reason}) + 1;
  std::vector<AttemptRow> rows;
  for (int line_number = 2; std::getline(file, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    const std::string where = path + ":" + std::to_string(line_number);
    if (f.size() < needed) throw std::runtime_error(where + ": expected at least " + std::to_string(needed) + " fields");
    AttemptRow row;
    row.outcome = f[outcome];
    row.reason = f[reason];
    if (row.outcome != "success" && row.outcome != "failure") {
      throw std::runtime_error(where + ": outcome must be success or failure, got '" + row.outcome + "'");
    }
    GraspRectangle& r = row.grasp;
    try {
      r.u = std::stod(f[u]);
      r.v = std::stod(f[v]);
      r.angle_rad = std::stod(f[angle]);
      r.opening_px = std::stod(f[opening]);
      r.jaw_px = std::stod(f[jaw]);
    } catch (const std::exception&) {
      throw std::runtime_error(where + ": not a number in '" + line + "'");
    }
    if (!std::isfinite(r.u + r.v + r.angle_rad + r.opening_px + r.jaw_px) || r.opening_px <= 0 || r.jaw_px <= 0) {
      throw std::runtime_error(where + ": a non-finite or non-positive field in '" + line + "'");
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<GraspRectangle> ReadAttemptFailures(const std::string& path) {
  std::vector<GraspRectangle> failures;
  for (const AttemptRow& row : ReadAttempts(path)) {
    if (row.outcome == "failure") failures.push_back(row.grasp);
  }
  return failures;
}

void WriteJacquardGrasps(const std::string& path, const std::vector<GraspRectangle>& grasps) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot write the grasp file");
  char line[160];
  for (const auto& g : grasps) {
    std::snprintf(line, sizeof(line), "%.5f;%.5f;%.4f;%.4f;%.4f\r\n", g.u, g.v,
                  -g.angle_rad * 180.0 / M_PI, g.opening_px, g.jaw_px);
    file << line;
  }
  if (!file) throw std::runtime_error(path + ": write failed");
}

cv::Mat ReadCornellPointCloud(const std::string& path, int width, int height) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the point cloud");
  std::string line;
  bool data = false;
  while (std::getline(file, line)) {
    if (line.rfind("DATA", 0) == 0) {
      if (line.find("ascii") == std::string::npos) throw std::runtime_error(path + ": only ASCII PCD is supported");
      data = true;
      break;
    }
  }
  if (!data) throw std::runtime_error(path + ": no DATA line (not a PCD file)");
  cv::Mat depth(height, width, CV_32FC1, cv::Scalar(0));
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    std::istringstream in(line);
    double x, y, z, rgb, index;
    if (!(in >> x >> y >> z >> rgb >> index)) continue;
    const long i = std::lround(index);
    if (i < 0 || i >= static_cast<long>(width) * height) {
      throw std::runtime_error(path + ": point " + std::to_string(line_number) + " has pixel index " +
                               std::to_string(i) + " outside " + std::to_string(width) + "x" +
                               std::to_string(height));
    }
    depth.at<float>(static_cast<int>(i / width), static_cast<int>(i % width)) =
        static_cast<float>(std::sqrt(x * x + y * y + z * z) / 1000.0);
  }
  return depth;
}

GraspSample LoadSample(const GraspSampleRef& ref, bool with_failures) {
  GraspSample s;
  s.ref = ref;
  cv::cvtColor(ReadImage(ref.rgb_path, cv::IMREAD_COLOR, "RGB"), s.rgb, cv::COLOR_BGR2RGB);
  if (EndsWith(ref.depth_path, ".txt")) {
    s.depth = ReadCornellPointCloud(ref.depth_path, s.rgb.cols, s.rgb.rows);
  } else {
    s.depth = ReadImage(ref.depth_path, cv::IMREAD_UNCHANGED, "depth");
    if (s.depth.type() != CV_32FC1) throw std::runtime_error(ref.depth_path + ": depth must be float32 metres");
    cv::Mat invalid = (s.depth != s.depth) | (s.depth < 0);
    s.depth.setTo(0.0f, invalid);
  }
  if (s.depth.size() != s.rgb.size()) {
    throw std::runtime_error(ref.depth_path + ": depth size differs from " + ref.rgb_path);
  }
  if (!ref.mask_path.empty() && fs::exists(ref.mask_path)) {
    s.mask = ReadImage(ref.mask_path, cv::IMREAD_GRAYSCALE, "mask");
  }
  s.positives = ref.format == "cornell" ? ReadCornellRectangles(ref.grasps_path, &s.skipped_rectangles)
                                        : ReadJacquardGrasps(ref.grasps_path, &s.skipped_rectangles);
  if (with_failures && !ref.attempts_path.empty()) s.failures = ReadAttemptFailures(ref.attempts_path);
  return s;
}

}  // namespace nasgrasp
