#pragma once

// cairn-localizer's ArUco mode (`algorithm: aruco`, configs/localizer/aruco*.yaml): the
// marker field and camera (`setup`), a marker localizer (analytical `planar`, `pnp`,
// `fused`, or any learned model bench-markers trained: per-marker, concept 1 or the CNN)
// and, with odometry, the filter that carries the pose between marker sightings
// (libs/markers/odometry_filter.h).

#include <string>
#include <vector>

#include "core/options.h"
#include "localizer_options.h"
#include "markers/localization.h"
#include "markers/learned_model.h"
#include "markers/odometry_filter.h"
#include "markers/pose_gate.h"
#include "markers/setup.h"

namespace cairn::localizer {

// odometry_channel "" = markers only: each marker pose that passes `gate` goes out as it is.
struct ArucoProcessOptions : LocalizerChannels {
  std::string markers_channel = "CAMERA_MARKERS";
  std::string image_channel = "CAMERA_IMAGE";  // read instead of markers by an image (CNN) model
  std::string marker_status_channel = "MARKER_LOCALIZER_STATUS";
  std::vector<double> initial_sigma_xyyaw{0.05, 0.05, 0.1};  // for an INITIAL_POSE without covariance
  double max_odometry_gap_s = 0.5;  // a frame further than this from any odometry is dropped
  double stale_after_s = 1.0;       // no marker pose for this long: the pose is odometry-only (stale)
  double lost_std_m = 0.1;          // position sigma beyond which the pose is not trusted (lost)
  template <class V> void visit(V& v) {
    v("markers_channel", markers_channel);
    v("image_channel", image_channel);
    visitChannels(v);
    v("marker_status_channel", marker_status_channel);
    v("initial_sigma_xyyaw", initial_sigma_xyyaw, options::Size(3));
    v("max_odometry_gap_s", max_odometry_gap_s, options::Range(0.0, 60.0));
    v("stale_after_s", stale_after_s, options::Range(0.0, 3600.0));
    v("lost_std_m", lost_std_m, options::Range(0.0, 1000.0));
  }
};

struct ArucoLocalizerProcessOptions {
  std::string algorithm = "aruco";
  markers::SetupOptions setup;
  markers::AnalyticalOptions analytical;
  // "" = analytical; else a model file from bench-markers (relative to the config). The
  // file holds its own options; analytical's viewing-angle and outlier gates apply to
  // per-marker models too.
  std::string learned_model;
  markers::PoseGateOptions gate;          // markers only
  markers::OdometryFilterOptions filter;  // with odometry
  ArucoProcessOptions process;
  template <class V> void visit(V& v) {
    v("algorithm", algorithm, options::OneOf{"aruco"});
    v("setup", setup);
    v("analytical", analytical);
    v("learned_model", learned_model);
    v("gate", gate);
    v("filter", filter);
    v("process", process);
  }
};

}  // namespace cairn::localizer
