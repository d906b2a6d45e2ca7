#pragma once

// cairn-fusion's wiring: input channels into the Fuser, the estimate out at a fixed
// rate on POSE_ODOM (pose2_stamped_t) and ODOM_ESTIMATE (odometry_estimate_t, with
// twist), and innovation statistics on FUSION_STATUS once a second.

#include <map>
#include <string>

#include "bus/runtime.h"
#include "fusion/fuser.h"
#include "fusion_messages.h"
#include "fusion_process_options.h"

namespace cairn::fusion {

class FusionNode {
 public:
  FusionNode(bus::Runtime& rt, FusionProcessOptions options);
  FusionNode(const FusionNode&) = delete;
  FusionNode& operator=(const FusionNode&) = delete;

  void publishEstimate();
  void publishStatus();

 private:
  void fuse(Input input, const std::string& channel, const Observation& observation);
  void reject(Input input, const std::string& channel, const std::string& reason);
  void onImu(const cairn::imu_t& msg);


  bus::Runtime& rt_;
  FusionProcessOptions options_;
  Fuser fuser_;
  GpsProjector gps_;
  ImuConversion imu_;                          // the mount's yaw may come from TF_STATIC
  std::map<std::string, double> mount_yaws_;  // TF_STATIC child frame -> yaw in its parent
};

}  // namespace cairn::fusion
