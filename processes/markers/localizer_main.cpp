// cairn-marker-localizer: the robot's pose on the marker field from CAMERA_MARKERS,
// on POSE_LOCALIZED (map frame), by the analytical methods (fused, pnp, planar) or a
// learned MLP model (configs/markers/). Frames without a trustworthy pose publish
// nothing; the counts are on MARKER_LOCALIZER_STATUS.

#include <memory>

#include "bus/runtime.h"
#include "localizer_node.h"

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, "marker_localizer", [](cairn::bus::Runtime& rt) {
    const auto options = rt.loadOptions<cairn::markers::LocalizerProcessOptions>();
    auto node = std::make_shared<cairn::markers::LocalizerNode>(rt, options);
    rt.every(1.0, [node] { node->publishStatus(); });
    rt.onShutdown([node] { node->publishStatus(); });
  });
}
