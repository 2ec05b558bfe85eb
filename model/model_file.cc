#include "model/model_file.h"

#include <filesystem>

#include "common/atomic_file.h"
#include <stdexcept>

namespace nasgrasp {
namespace {

constexpr const char* kArchKey = "nasgrasp_arch";
constexpr const char* kFormatKey = "nasgrasp_format";
constexpr int64_t kFormat = 1;

}  // namespace

void SaveModel(const std::string& path, GraspNetworkImpl& network) {
  WriteAtomically(path, [&](const std::string& tmp) {
    try {
      torch::serialize::OutputArchive archive;
      archive.write(kFormatKey, c10::IValue(kFormat));
      archive.write(kArchKey, c10::IValue(network.spec.Serialize()));
      network.save(archive);
      archive.save_to(tmp);
    } catch (const c10::Error& e) {
      throw std::runtime_error(std::string("cannot write model file: ") + e.what_without_backtrace());
    }
    return true;
  });
}

std::shared_ptr<GraspNetworkImpl> LoadModel(const std::string& path,
                                            const std::optional<ArchSpec>& expected) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": model file not found");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error&) {
    throw std::runtime_error(path + ": not a readable model file (truncated or corrupt)");
  }
  c10::IValue arch_value, format_value;
  if (!archive.try_read(kArchKey, arch_value) || !arch_value.isString() ||
      !archive.try_read(kFormatKey, format_value) || !format_value.isInt()) {
    throw std::runtime_error(path + ": not a nasgrasp model file (no architecture description)");
  }
  if (format_value.toInt() != kFormat) {
    throw std::runtime_error(path + ": model file format " + std::to_string(format_value.toInt()) +
                             ", this build reads " + std::to_string(kFormat));
  }
  ArchSpec spec;
  try {
    spec = ArchSpec::Parse(arch_value.toStringRef());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": bad architecture description: " + e.what());
  }
  if (expected && expected->Serialize() != spec.Serialize()) {
    throw std::runtime_error(path + ": holds architecture '" + spec.Serialize() + "', expected '" +
                             expected->Serialize() + "'");
  }
  auto network = BuildNetwork(spec);
  try {
    network->load(archive);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path + ": weights do not fit architecture '" + spec.Serialize() +
                             "': " + e.what_without_backtrace());
  }
  network->eval();
  return network;
}

void OverrideDepthScaling(const std::string& name, GraspNetworkImpl* network) {
  if (!name.empty()) network->spec.depth_scaling = ParseDepthScaling(name);
}

}  // namespace nasgrasp
