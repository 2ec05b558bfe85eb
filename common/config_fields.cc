#include "common/config_fields.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace nasgrasp {
namespace internal {

std::string FormatDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char text[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(text, sizeof(text), "%.*g", precision, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  const std::string shortest = text;
  const double size = std::abs(v);
  if (shortest.find('e') == std::string::npos || size < 1e-4 || size >= 1e15) return shortest;
  for (int decimals = 0; decimals <= 17; ++decimals) {  // 100 rather than 1e+02
    std::snprintf(text, sizeof(text), "%.*f", decimals, v);
    if (std::strtod(text, nullptr) == v) return text;
  }
  return shortest;
}

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace internal

void YamlReadArchive::Finish() {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (const auto& v : visited_) known = known || v == key;
    if (!known) Fail(prefix_ + key, "unknown field (valid: " + internal::JoinNames(visited_) + ")");
  }
}

std::vector<std::string> DiffYaml(const YAML::Node& a, const YAML::Node& b, const std::string& prefix) {
  auto text = [](const YAML::Node& n) {
    if (!n || n.IsNull()) return std::string("absent");
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e << YAML::Flow << n;
    return std::string(e.c_str());
  };
  const std::string here = prefix.empty() ? "(top)" : prefix;
  if (a && b && a.IsMap() && b.IsMap()) {
    std::vector<std::string> out;
    std::set<std::string> keys;
    for (const auto& kv : a) keys.insert(kv.first.as<std::string>());
    for (const auto& kv : b) keys.insert(kv.first.as<std::string>());
    for (const auto& key : keys) {
      for (auto& d : DiffYaml(a[key], b[key], prefix.empty() ? key : prefix + "." + key)) out.push_back(std::move(d));
    }
    return out;
  }
  if (a && b && a.IsSequence() && b.IsSequence() && a.size() == b.size()) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (auto& d : DiffYaml(a[i], b[i], prefix + "[" + std::to_string(i) + "]")) out.push_back(std::move(d));
    }
    return out;
  }
  if (text(a) == text(b)) return {};
  return {here + ": " + text(a) + " -> " + text(b)};
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

YAML::Node LoadYamlFile(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the " + what);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void ThrowIfProblems(const std::string& path, const std::string& what, const std::vector<std::string>& problems) {
  if (problems.empty()) return;
  std::string message = path + ": invalid " + what + ":";
  for (const auto& p : problems) message += "\n  " + p;
  throw std::runtime_error(message);
}

}  // namespace nasgrasp
