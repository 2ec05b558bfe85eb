#pragma once
// One field table per config struct, as Drake's Serialize: the struct lists each field once, with
// its YAML name and its validator, and the in-class initialiser is its one default. The same table
// reads YAML (strictly: unknown fields, bad values and failed checks are all collected, each
// naming the field), writes YAML (every field, so what a run writes reads back to the same
// struct) and compares two structs field by field.
//
//   struct GripperConfig {
//     double force_limit_n = 40.0;  ///< [N]
//     template <typename Archive>
//     void Serialize(Archive* a) {
//       a->Visit("force_limit_n", &force_limit_n, InRange(0.0, 250.0, false, true));
//     }
//   };
//
// Field kinds: bool, int, std::uint64_t, double, std::string, std::vector<double | int>, Eigen
// fixed-size vectors, nested structs with Serialize, std::vector and std::optional of those;
// enums through VisitEnum with their names.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/field_checks.h"

namespace nasgrasp {

template <typename E>
using EnumNames = std::vector<std::pair<E, const char*>>;

namespace internal {

template <typename T>
inline constexpr bool kIsStruct = std::is_class_v<T> && !std::is_same_v<T, std::string>;

template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};
template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <typename T>
struct IsEigen : std::false_type {};
template <typename S, int N>
struct IsEigen<Eigen::Matrix<S, N, 1>> : std::true_type {};

/// The shortest decimal text that reads back as exactly `v` (no exponent for ordinary sizes).
std::string FormatDouble(double v);
std::string Describe(const YAML::Node& node);
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace internal

/// Reads a YAML map into a struct through its Serialize; problems are collected, not thrown.
class YamlReadArchive {
 public:
  static constexpr bool kReading = true;
  /// `prefix`: the field path of `node` ("" for the top level, else ending in ".").
  YamlReadArchive(YAML::Node node, std::string prefix, std::vector<std::string>* problems)
      : node_(std::move(node)), prefix_(std::move(prefix)), problems_(problems) {}

  template <typename T, typename Check = NoCheck>
  void Visit(const char* name, T* value, Check check = {}) {
    visited_.push_back(name);
    const YAML::Node child = node_[name];
    if (!child || child.IsNull()) return;
    if (Read(child, prefix_ + name, value)) Report(name, check(*value));
  }

  template <typename E>
  void VisitEnum(const char* name, E* value, const EnumNames<E>& names) {
    visited_.push_back(name);
    const YAML::Node child = node_[name];
    if (!child || child.IsNull()) return;
    std::vector<std::string> valid;
    for (const auto& [e, text] : names) {
      valid.push_back(text);
      if (child.IsScalar() && child.Scalar() == text) {
        *value = e;
        return;
      }
    }
    Fail(prefix_ + name, "must be one of " + internal::JoinNames(valid) + " (got " + internal::Describe(child) + ")");
  }

  /// A check across fields (reported under `name`); writers ignore it.
  void Require(bool ok, const char* name, const std::string& what) {
    if (!ok) Fail(prefix_ + name, what);
  }
  /// Whether the YAML gave the field (defaults that follow other fields need it).
  bool Has(const char* name) const { return static_cast<bool>(node_[name]); }
  /// Whether the YAML gave the field as exactly this text (a field of two forms needs it).
  bool IsText(const char* name, const char* text) const {
    const YAML::Node n = node_[name];
    return n && n.IsScalar() && n.Scalar() == text;
  }

  /// Reports the keys no Visit asked for.
  void Finish();

 private:
  void Fail(const std::string& field, const std::string& what) { problems_->push_back(field + ": " + what); }
  void Report(const char* name, const std::string& bad) {
    if (!bad.empty()) Fail(prefix_ + name, bad);
  }

  template <typename T>
  bool Read(const YAML::Node& node, const std::string& field, T* value) {
    if constexpr (internal::IsOptional<T>::value) {
      value->emplace();
      return Read(node, field, &**value);
    } else if constexpr (internal::IsVector<T>::value) {
      if (!node.IsSequence()) return Bad(field, node, "a list");
      T out;
      bool ok = true;
      for (std::size_t i = 0; i < node.size(); ++i) {
        typename T::value_type item{};
        ok = Read(node[i], field + "[" + std::to_string(i) + "]", &item) && ok;
        out.push_back(std::move(item));
      }
      if (ok) *value = std::move(out);
      return ok;
    } else if constexpr (internal::IsEigen<T>::value) {
      std::vector<typename T::Scalar> v;
      if (!node.IsSequence() || node.size() != static_cast<std::size_t>(T::RowsAtCompileTime)) {
        return Bad(field, node, std::to_string(T::RowsAtCompileTime) + " numbers");
      }
      if (!Read(node, field, &v)) return false;
      for (int i = 0; i < T::RowsAtCompileTime; ++i) (*value)[i] = v[i];
      return true;
    } else if constexpr (internal::kIsStruct<T>) {
      if (!node.IsMap()) return Bad(field, node, "a map");
      YamlReadArchive child(node, field + ".", problems_);
      value->Serialize(&child);
      child.Finish();
      return true;
    } else {
      if (!node.IsScalar()) return Bad(field, node, ScalarKind<T>());
      try {
        *value = node.as<T>();
      } catch (const YAML::Exception&) {
        return Bad(field, node, ScalarKind<T>());
      }
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(*value)) return Bad(field, node, "a finite number");
      }
      return true;
    }
  }

  bool Bad(const std::string& field, const YAML::Node& node, const std::string& expected) {
    Fail(field, "bad value " + internal::Describe(node) + " (expected " + expected + ")");
    return false;
  }

  template <typename T>
  static const char* ScalarKind() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    else if constexpr (std::is_integral_v<T>) return "a whole number";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else return "a text";
  }

  YAML::Node node_;
  std::string prefix_;
  std::vector<std::string>* problems_;
  std::vector<std::string> visited_;
};

/// Writes every field of a struct into a YAML map through its Serialize.
class YamlWriteArchive {
 public:
  static constexpr bool kReading = false;
  template <typename T, typename Check = NoCheck>
  void Visit(const char* name, T* value, Check = {}) {
    if constexpr (internal::IsOptional<T>::value) {
      if (!value->has_value()) return;
      node_[name] = Encode(**value);
    } else {
      node_[name] = Encode(*value);
    }
  }
  template <typename E>
  void VisitEnum(const char* name, E* value, const EnumNames<E>& names) {
    for (const auto& [e, text] : names) {
      if (e == *value) node_[name] = text;
    }
  }
  void Require(bool, const char*, const std::string&) {}
  bool Has(const char*) const { return true; }
  bool IsText(const char*, const char*) const { return false; }
  const YAML::Node& node() const { return node_; }

  template <typename T>
  static YAML::Node Encode(const T& value) {
    if constexpr (internal::IsVector<T>::value || internal::IsEigen<T>::value) {
      YAML::Node seq(YAML::NodeType::Sequence);
      bool leaves = true;
      for (int i = 0; i < static_cast<int>(value.size()); ++i) {
        seq.push_back(Encode(value[i]));
        leaves = leaves && seq[i].IsScalar();
      }
      if (leaves) seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    } else if constexpr (internal::kIsStruct<T>) {
      YamlWriteArchive child;
      T copy = value;
      copy.Serialize(&child);
      return child.node_;
    } else if constexpr (std::is_floating_point_v<T>) {
      return YAML::Node(internal::FormatDouble(value));
    } else {
      return YAML::Node(value);
    }
  }

 private:
  YAML::Node node_{YAML::NodeType::Map};
};

/// Reads `node` into `config` (fields it does not give keep their values); problems are appended
/// as "prefix.field: what".
template <typename T>
void ReadFields(const YAML::Node& node, T* config, std::vector<std::string>* problems, const std::string& prefix = "") {
  YamlReadArchive archive(node, prefix, problems);
  config->Serialize(&archive);
  archive.Finish();
}

/// Every field of `config` as YAML.
template <typename T>
YAML::Node WriteFields(const T& config) {
  return YamlWriteArchive::Encode(config);
}

/// The fields where two YAML trees differ, each "path: a -> b" (missing sides show as "absent").
std::vector<std::string> DiffYaml(const YAML::Node& a, const YAML::Node& b, const std::string& prefix = "");

/// The fields where two configs differ, through their one field table.
template <typename T>
std::vector<std::string> DiffFields(const T& a, const T& b) {
  return DiffYaml(WriteFields(a), WriteFields(b));
}

/// Block-style YAML text of a tree, ending in a newline.
std::string EmitYaml(const YAML::Node& node);

/// Parses a YAML file. @throws std::runtime_error naming the file (and the line for a syntax error).
YAML::Node LoadYamlFile(const std::string& path, const std::string& what);

/// The problems as one message: "<path>: invalid <what>:\n  field: problem\n  ...".
/// @throws std::runtime_error with that message when there are any.
void ThrowIfProblems(const std::string& path, const std::string& what, const std::vector<std::string>& problems);

}  // namespace nasgrasp
