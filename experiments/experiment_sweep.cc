#include "experiments/experiment_sweep.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/config_fields.h"

namespace nasgrasp {
namespace {

// One step of a field path: a map key, then optionally [i] or [*].
struct Step {
  std::string key;
  bool indexed = false, every = false;
  std::size_t index = 0;
};

std::vector<Step> ParsePath(const std::string& path) {
  std::vector<Step> steps;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    Step s;
    const std::size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      if (part.back() != ']') throw std::invalid_argument("'" + path + "': expected ] after [");
      const std::string inside = part.substr(bracket + 1, part.size() - bracket - 2);
      s.indexed = true;
      s.every = inside == "*";
      if (!s.every) {
        if (inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos) {
          throw std::invalid_argument("'" + path + "': an index is a number or *");
        }
        s.index = std::stoul(inside);
      }
      part = part.substr(0, bracket);
    }
    if (part.empty() || part.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      throw std::invalid_argument("'" + path + "': a field path is names joined by dots (trial.force_limit_n)");
    }
    s.key = part;
    steps.push_back(s);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return steps;
}

// Sets the field at steps[i..] below `node` to `value`; a list step must name an existing item.
void Set(YAML::Node node, const std::vector<Step>& steps, std::size_t i, const YAML::Node& value,
         const std::string& path) {
  const Step& s = steps[i];
  const bool last = i + 1 == steps.size();
  if (!s.indexed) {
    if (last) {
      node[s.key] = YAML::Clone(value);
    } else {
      YAML::Node child = node[s.key];
      if (!child) node[s.key] = YAML::Node(YAML::NodeType::Map);
      Set(node[s.key], steps, i + 1, value, path);
    }
    return;
  }
  YAML::Node list = node[s.key];
  if (!list || !list.IsSequence()) throw std::invalid_argument("'" + path + "': " + s.key + " is not a list here");
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!s.every && k != s.index) continue;
    if (last) {
      list[k] = YAML::Clone(value);
    } else {
      Set(list[k], steps, i + 1, value, path);
    }
  }
  if (!s.every && s.index >= list.size()) {
    throw std::invalid_argument("'" + path + "': " + s.key + " has " + std::to_string(list.size()) + " items");
  }
}

std::vector<std::string> RangeValues(const YAML::Node& range, const std::string& where) {
  if (!range.IsSequence() || range.size() != 3) throw std::runtime_error(where + "sweep.range: expected [from, to, step]");
  double from = 0, to = 0, step = 0;
  try {
    from = range[0].as<double>();
    to = range[1].as<double>();
    step = range[2].as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where + "sweep.range: expected three numbers [from, to, step]");
  }
  if (!(step > 0) || !(to >= from) || !std::isfinite(from) || !std::isfinite(to) || (to - from) / step > 1000) {
    throw std::runtime_error(where + "sweep.range: expected from <= to and a step > 0 giving at most 1000 values");
  }
  std::vector<std::string> values;
  for (int k = 0; from + k * step <= to + 1e-9 * step; ++k) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.9g", from + k * step);  // 10, not 10.000000: whole-number fields read it
    values.push_back(text);
  }
  return values;
}

}  // namespace

std::optional<Sweep> ReadSweep(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path, "experiment file");
  if (!root.IsMap() || !root["sweep"]) return std::nullopt;
  const YAML::Node block = root["sweep"];
  const std::string where = path + ": ";
  if (!block.IsMap() || !block["field"] || !block["field"].IsScalar()) {
    throw std::runtime_error(where + "sweep.field: missing (the path of the field to sweep, e.g. trial.force_limit_n)");
  }
  for (const auto& kv : block) {
    const std::string key = kv.first.as<std::string>();
    if (key != "field" && key != "values" && key != "range") throw std::runtime_error(where + "sweep." + key + ": unknown field");
  }
  Sweep sweep;
  sweep.field = block["field"].Scalar();
  try {
    ParsePath(sweep.field);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + "sweep.field: " + e.what());
  }
  if (block["values"] && block["range"]) throw std::runtime_error(where + "sweep: give values or range, not both");
  if (block["values"]) {
    if (!block["values"].IsSequence() || block["values"].size() == 0) {
      throw std::runtime_error(where + "sweep.values: expected a non-empty list");
    }
    for (const auto& v : block["values"]) {
      YAML::Emitter out;
      out << YAML::Flow << v;
      sweep.values.push_back(out.c_str());
    }
  } else if (block["range"]) {
    sweep.values = RangeValues(block["range"], where);
  } else {
    throw std::runtime_error(where + "sweep: give values: [...] or range: [from, to, step]");
  }
  return sweep;
}

Experiment SweptExperiment(const std::string& path, const Sweep& sweep, std::size_t k) {
  YAML::Node root = YAML::Clone(LoadYamlFile(path, "experiment file"));
  root.remove("sweep");
  try {
    Set(root, ParsePath(sweep.field), 0, YAML::Load(sweep.values.at(k)), sweep.field);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": sweep.field: " + e.what());
  }
  try {
    return ExperimentFromYaml(root, path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "\n(with " + sweep.field + " = " + sweep.values[k] + ", value " +
                             std::to_string(k) + " of the sweep)");
  }
}

}  // namespace nasgrasp
