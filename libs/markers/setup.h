#pragma once

// The pieces every marker component shares: the field layout (a file of its own), the
// camera and how frames are rendered. Configs carry them as a `setup:` map, usually by
// `extends: setup.yaml` (configs/markers/).

#include <memory>
#include <string>

#include "markers/camera_model.h"
#include "markers/field_layout.h"
#include "markers/marker_renderer.h"

namespace cairn::markers {

struct SetupOptions {
  std::string field_file = "field.yaml";  // beside the config or a file it extends, or absolute
  CameraOptions camera;
  RenderOptions render;
  template <class V> void visit(V& v) {
    v("field_file", field_file);
    v("camera", camera);
    v("render", render);
  }
};

struct Setup {
  std::unique_ptr<FieldLayout> layout;
  std::unique_ptr<CameraModel> camera;
  RenderOptions render;
};

// Loads the field layout that `options` names, found beside `config_path` or beside a
// file it extends.
Setup makeSetup(const SetupOptions& options, const std::string& config_path);
// Loads a file with a top-level `setup:` map (e.g. configs/markers/setup.yaml).
Setup loadSetupFile(const std::string& path);

}  // namespace cairn::markers
