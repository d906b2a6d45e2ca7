#pragma once

// cairn-marker-localizer's wiring: CAMERA_MARKERS into a MarkerLocalizer (analytical or
// learned), the result through a PoseGate onto POSE_LOCALIZED, counters on
// MARKER_LOCALIZER_STATUS once a second. A frame without a pose publishes nothing.

#include <memory>

#include "bus/runtime.h"
#include "cairn/camera_markers_t.hpp"
#include "marker_process_options.h"

namespace cairn::markers {

class LocalizerNode {
 public:
  LocalizerNode(bus::Runtime& rt, LocalizerProcessOptions options);
  LocalizerNode(const LocalizerNode&) = delete;
  LocalizerNode& operator=(const LocalizerNode&) = delete;
  void publishStatus();

 private:
  void onMarkers(const cairn::camera_markers_t& msg);

  bus::Runtime& rt_;
  LocalizerProcessOptions options_;
  Setup setup_;
  std::unique_ptr<MlpModel> model_;
  std::unique_ptr<MarkerLocalizer> localizer_;
  PoseGate gate_;
  std::string last_status_ = "waiting";
  int64_t frames_ = 0, published_ = 0, without_pose_ = 0, used_ = 0, unknown_ = 0, grazing_ = 0, outliers_ = 0;
};

}  // namespace cairn::markers
