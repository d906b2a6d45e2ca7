// cairn-marker-detector: ArUco markers in camera images (CAMERA_IMAGE, image_t) with
// their poses in the camera, on CAMERA_MARKERS. Images that do not decode or have the
// wrong size are dropped and counted, and still produce a CAMERA_MARKERS with their status.

#include <memory>

#include "bus/runtime.h"
#include "marker_messages.h"
#include "marker_process_options.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "marker-detector", "ArUco markers in camera images, with their poses in the camera",
    {"CAMERA_IMAGE"},
    {"CAMERA_MARKERS"}};

int main(int argc, char** argv) {
  using namespace cairn::markers;
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    const auto options = rt.loadOptions<DetectorProcessOptions>();
    auto setup = std::make_shared<Setup>(makeSetup(options.setup, rt.flags().config_path));
    auto detector = std::make_shared<MarkerDetector>(*setup->layout, *setup->camera, options.detector);
    auto counts = std::make_shared<std::array<int64_t, 2>>();  // images, with markers
    rt.bus().subscribe<cairn::image_t>(options.image_in, [&rt, options, setup, detector, counts](const cairn::image_t& msg) {
      std::string reason;
      DetectionResult result;
      if (const auto image = fromImageMsg(msg, &reason)) {
        result = detector->detect(*image);
      } else {
        result.status = DetectionStatus::kCorruptImage;
      }
      if (result.status == DetectionStatus::kCorruptImage || result.status == DetectionStatus::kWrongSize) {
        rt.bus().countDropped(options.image_in, reason.empty() ? toString(result.status) : reason);
      }
      ++(*counts)[0];
      if (result.status == DetectionStatus::kOk) ++(*counts)[1];
      rt.bus().publish(options.markers_out, toMarkersMsg(rt.now(), msg.utime, msg.frame_id, result));
      rt.setState(std::to_string((*counts)[0]) + " images, " + std::to_string((*counts)[1]) + " with markers");
    });
  });
}
