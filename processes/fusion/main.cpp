// cairn-fusion: fuses wheel odometry, IMU, GPS and pose corrections with an EKF, UKF
// or adaptive UKF (configs/fusion.yaml) into a smooth pose in the odom frame.

#include <memory>

#include "bus/runtime.h"
#include "fusion_node.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "fusion", "wheel odometry, IMU, GPS and pose corrections fused by an EKF, UKF or adaptive UKF",
    {"ODOM_WHEEL", "IMU", "GPS", "POSE_CORRECTION", "TF_STATIC"},
    {"POSE_ODOM", "ODOM_ESTIMATE", "FUSION_STATUS"}};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    const auto options = rt.loadOptions<cairn::fusion::FusionProcessOptions>();
    auto node = std::make_shared<cairn::fusion::FusionNode>(rt, options);
    rt.every(1.0 / options.publish_rate_hz, [node] { node->publishEstimate(); });
    rt.every(1.0, [node] { node->publishStatus(); });
    rt.onShutdown([node] { node->publishStatus(); });  // the final counts, for offline runs
  });
}
