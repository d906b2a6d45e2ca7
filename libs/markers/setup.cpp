#include "markers/setup.h"

#include <filesystem>

namespace cairn::markers {
namespace {

struct SetupFile {
  SetupOptions setup;
  template <class V> void visit(V& v) { v("setup", setup); }
};

}  // namespace

Setup makeSetup(const SetupOptions& options, const std::string& config_path) {
  std::filesystem::path field(options.field_file);
  if (field.is_relative()) field = std::filesystem::path(config_path).parent_path() / field;
  Setup setup;
  setup.layout = std::make_unique<FieldLayout>(options::loadFile<FieldLayoutOptions>(field.string()));
  setup.camera = std::make_unique<CameraModel>(options.camera);
  setup.render = options.render;
  return setup;
}

Setup loadSetupFile(const std::string& path) { return makeSetup(options::loadFile<SetupFile>(path).setup, path); }

}  // namespace cairn::markers
