#include "markers/setup.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

namespace cairn::markers {
namespace {

struct SetupFile {
  SetupOptions setup;
  template <class V> void visit(V& v) { v("setup", setup); }
};

// A relative path is looked up beside the config, then beside each file it extends,
// so that a config elsewhere can extend configs/markers/*.yaml.
std::filesystem::path resolve(const std::string& relative, const std::string& config_path) {
  std::filesystem::path current(config_path);
  for (int depth = 0; depth < 16 && !current.empty(); ++depth) {
    const std::filesystem::path candidate = current.parent_path() / relative;
    if (std::filesystem::exists(candidate)) return candidate;
    std::filesystem::path next;
    try {
      const YAML::Node node = YAML::LoadFile(current.string());
      if (node.IsMap() && node["extends"]) next = current.parent_path() / node["extends"].as<std::string>();
    } catch (const YAML::Exception&) {
    }
    current = next;
  }
  return std::filesystem::path(config_path).parent_path() / relative;
}

}  // namespace

Setup makeSetup(const SetupOptions& options, const std::string& config_path) {
  std::filesystem::path field(options.field_file);
  if (field.is_relative()) field = resolve(options.field_file, config_path);
  Setup setup;
  setup.layout = std::make_unique<FieldLayout>(options::loadFile<FieldLayoutOptions>(field.string()));
  setup.camera = std::make_unique<CameraModel>(options.camera);
  setup.render = options.render;
  return setup;
}

Setup loadSetupFile(const std::string& path) { return makeSetup(options::loadFile<SetupFile>(path).setup, path); }

}  // namespace cairn::markers
