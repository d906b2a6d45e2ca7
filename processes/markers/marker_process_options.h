#pragma once

// Options of the three marker processes: cairn-camera-sim (a simulated camera driving
// a loop on the field), cairn-marker-detector (images -> CAMERA_MARKERS) and
// cairn-marker-localizer (CAMERA_MARKERS -> POSE_LOCALIZED).

#include <string>

#include "core/options.h"
#include "markers/dataset.h"
#include "markers/image_effects.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/mlp_localizer.h"
#include "markers/pose_gate.h"
#include "markers/setup.h"

namespace cairn::markers {

struct CameraSimOptions {
  SetupOptions setup;
  ImageEffects effects;
  GridSpec region;            // the loop stays inside it (x/y bounds; step and headings unused)
  double loop_period_s = 20.0;
  double rate_hz = 10.0;
  std::string encoding = "png";
  int64_t seed = 1;
  std::string image_out = "CAMERA_IMAGE";
  std::string truth_out = "GROUND_TRUTH";
  std::string frame_id = "camera";
  template <class V> void visit(V& v) {
    v("setup", setup);
    v("effects", effects);
    v("region", region);
    v("loop_period_s", loop_period_s, options::Range(0.1, 1e5));
    v("rate_hz", rate_hz, options::Range(0.1, 200.0));
    v("encoding", encoding, options::OneOf{"png", "mono8"});
    v("seed", seed);
    v("image_out", image_out);
    v("truth_out", truth_out);
    v("frame_id", frame_id);
  }
};

struct DetectorProcessOptions {
  SetupOptions setup;
  DetectorOptions detector;
  std::string image_in = "CAMERA_IMAGE";
  std::string markers_out = "CAMERA_MARKERS";
  template <class V> void visit(V& v) {
    v("setup", setup);
    v("detector", detector);
    v("image_in", image_in);
    v("markers_out", markers_out);
  }
};

struct LocalizerProcessOptions {
  SetupOptions setup;
  AnalyticalOptions analytical;
  std::string mlp_model;  // "" = analytical; else a model prefix from bench-markers
  MlpOptions mlp;
  PoseGateOptions gate;
  std::string markers_in = "CAMERA_MARKERS";
  std::string pose_out = "POSE_LOCALIZED";
  std::string status_out = "MARKER_LOCALIZER_STATUS";
  std::string frame_id = "map";
  std::string child_frame_id = "base_link";
  template <class V> void visit(V& v) {
    v("setup", setup);
    v("analytical", analytical);
    v("mlp_model", mlp_model);
    v("mlp", mlp);
    v("gate", gate);
    v("markers_in", markers_in);
    v("pose_out", pose_out);
    v("status_out", status_out);
    v("frame_id", frame_id);
    v("child_frame_id", child_frame_id);
  }
};

}  // namespace cairn::markers
