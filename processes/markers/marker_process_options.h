#pragma once

// Options of the marker processes: cairn-camera-sim (a simulated camera and wheel
// odometry driving a loop on the field) and cairn-marker-detector (images ->
// CAMERA_MARKERS). cairn-localizer's ArUco mode turns CAMERA_MARKERS into
// POSE_LOCALIZED (processes/localizer/aruco_options.h).

#include <cmath>
#include <string>

#include "core/options.h"
#include "markers/dataset.h"
#include "markers/image_effects.h"
#include "markers/localization.h"
#include "markers/marker_detector.h"
#include "markers/odometry_model.h"
#include "markers/setup.h"

namespace cairn::markers {

struct CameraSimOptions {
  SetupOptions setup;
  ImageEffects effects;
  GridSpec region;            // the loop stays inside it (x/y bounds; step and headings unused)
  double loop_period_s = 20.0;
  double rate_hz = 10.0;
  // Odometry and ground truth come at this rate, a whole multiple of rate_hz.
  double odometry_rate_hz = 50.0;
  OdometryNoise odometry;
  // Every blind_period_s the camera sees nothing for blind_s (lens covered, someone in
  // front): markers out of view for a while. 0 = never.
  double blind_period_s = 0.0;
  double blind_s = 0.0;
  std::string encoding = "png";
  int64_t seed = 1;
  std::string image_out = "CAMERA_IMAGE";
  std::string odometry_out = "ODOM_WHEEL";
  std::string truth_out = "GROUND_TRUTH";
  std::string frame_id = "camera";
  template <class V> void visit(V& v) {
    v("setup", setup);
    v("effects", effects);
    v("region", region);
    v("loop_period_s", loop_period_s, options::Range(0.1, 1e5));
    v("rate_hz", rate_hz, options::Range(0.1, 200.0));
    v("odometry_rate_hz", odometry_rate_hz, options::Range(0.1, 1000.0));
    v("odometry", odometry);
    v("blind_period_s", blind_period_s, options::Range(0.0, 1e5));
    v("blind_s", blind_s, options::Range(0.0, 1e5));
    v("encoding", encoding, options::OneOf{"png", "mono8"});
    v("seed", seed);
    v("image_out", image_out);
    v("odometry_out", odometry_out);
    v("truth_out", truth_out);
    v("frame_id", frame_id);
  }
  int odometryPerFrame() const { return static_cast<int>(std::lround(odometry_rate_hz / rate_hz)); }
  bool isValid(std::string* error) const {
    if (odometryPerFrame() < 1 || std::abs(odometryPerFrame() * rate_hz - odometry_rate_hz) > 1e-6 * odometry_rate_hz) {
      *error = "odometry_rate_hz must be a whole multiple of rate_hz";
      return false;
    }
    if (blind_period_s > 0.0 && blind_s >= blind_period_s) {
      *error = "blind_s must be shorter than blind_period_s";
      return false;
    }
    return true;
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

}  // namespace cairn::markers
