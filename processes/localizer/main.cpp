// cairn-localizer: AMCL or scan-to-map localization on a saved map, or (`algorithm:
// aruco`) ArUco markers fused with odometry, live or over a log:
//   cairn-localizer --config configs/localizer/sim.yaml --offline IN.lcmlog -o OUT.lcmlog
//   cairn-localizer --config configs/localizer/aruco.yaml --offline IN.lcmlog -o OUT.lcmlog

#include "bus/runtime.h"
#include "localizer_node.h"
#ifdef CAIRN_LOCALIZER_ARUCO
#include "aruco_node.h"
#endif

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, "localizer", [](cairn::bus::Runtime& rt) {
    // `algorithm: aruco` selects the marker mode (its own keys); every other config is a scan localizer's.
    const std::string& path = rt.flags().config_path;
    const YAML::Node config = path.empty() ? YAML::Node() : cairn::options::parseYamlFile(path);
    if (config["algorithm"] && config["algorithm"].IsScalar() && config["algorithm"].Scalar() == "aruco") {
#ifdef CAIRN_LOCALIZER_ARUCO
      cairn::localizer::attachArucoLocalizer(
          rt, cairn::options::loadNode<cairn::localizer::ArucoLocalizerProcessOptions>(config, path));
      return;
#else
      throw cairn::options::Error(path + ": algorithm: aruco: this build left out libs/markers (CAIRN_EXCLUDE)");
#endif
    }
    cairn::localizer::attachLocalizer(rt, rt.loadOptions<cairn::localizer::LocalizerProcessOptions>());
  });
}
