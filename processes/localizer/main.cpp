// cairn-localizer: AMCL or scan-to-map localization on a saved map, or (`algorithm:
// aruco`) ArUco markers fused with odometry, live or over a log:
//   cairn-localizer --config configs/localizer/sim.yaml --offline IN.lcmlog -o OUT.lcmlog
//   cairn-localizer --config configs/localizer/aruco.yaml --offline IN.lcmlog -o OUT.lcmlog

#include "bus/runtime.h"
#include "localizer_node.h"
#ifdef CAIRN_LOCALIZER_ARUCO
#include "aruco_node.h"
#endif

namespace cairn::localizer {

// `algorithm` picks the mode and so the keys: amcl or scan_to_map on a saved map
// (localizer_options.h), aruco the marker mode (aruco_options.h; not in a build that leaves
// out libs/markers, where `aruco` is not one of the choices).
struct LocalizerConfig {
  std::string algorithm = "amcl";
  LocalizerProcessOptions scan;
#ifdef CAIRN_LOCALIZER_ARUCO
  ArucoLocalizerProcessOptions aruco;
#endif
  template <class V> void visit(V& v) {
#ifdef CAIRN_LOCALIZER_ARUCO
    v("algorithm", algorithm, options::OneOf{"amcl", "scan_to_map", "aruco"});
    if (algorithm == "aruco") {
      aruco.visit(v);
      return;
    }
#endif
    scan.visit(v);
    algorithm = scan.localizer.algorithm;
  }
};

}  // namespace cairn::localizer

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "localizer", "AMCL or scan-to-map localization on a saved map, or ArUco markers fused with odometry",
    {"LIDAR_SCAN", "ODOM_WHEEL", "INITIAL_POSE", "CAMERA_MARKERS (aruco)", "CAMERA_IMAGE (aruco with the CNN)"},
    {"POSE_LOCALIZED", "TF_MAP_ODOM", "LOCALIZATION_STATUS", "MAP (the loaded map)", "MARKER_LOCALIZER_STATUS (aruco)"}};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    const auto config = rt.loadOptions<cairn::localizer::LocalizerConfig>();
#ifdef CAIRN_LOCALIZER_ARUCO
    if (config.algorithm == "aruco") {
      cairn::localizer::attachArucoLocalizer(rt, config.aruco);
      return;
    }
#endif
    cairn::localizer::attachLocalizer(rt, config.scan);
  });
}
