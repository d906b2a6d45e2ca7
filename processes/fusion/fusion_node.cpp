#include "fusion_node.h"

#include <cmath>

namespace cairn::fusion {

FusionNode::FusionNode(bus::Runtime& rt, FusionProcessOptions options)
    : rt_(rt), options_(std::move(options)), fuser_(options_.fusion), gps_(options_.gps), imu_(options_.imu) {
  const FusionChannels& ch = options_.channels;
  bus::Bus& bus = rt_.bus();
  if (options_.fusion.odom.enabled) {
    bus.subscribe<cairn::wheel_odometry_t>(
        ch.odom, [this](const cairn::wheel_odometry_t& msg) { fuse(Input::kOdom, options_.channels.odom, fromMsg(msg)); });
  }
  if (options_.fusion.imu.enabled) {
    bus.subscribe<cairn::imu_t>(ch.imu, [this](const cairn::imu_t& msg) { onImu(msg); });
    if (options_.imu.mount_yaw_from_tf_static) {
      bus.subscribe<cairn::static_transform_t>(ch.tf_static, [this](const cairn::static_transform_t& msg) {
        if (std::isfinite(msg.yaw_rad)) {
          mount_yaws_[msg.child_frame_id] = msg.yaw_rad;
        } else {
          rt_.bus().countDropped(options_.channels.tf_static, "mount yaw not finite");
        }
      });
    }
  }
  if (options_.fusion.gps.enabled) {
    bus.subscribe<cairn::gps_fix_t>(ch.gps, [this](const cairn::gps_fix_t& msg) {
      std::string reason;
      std::optional<Eigen::Vector2d> estimate_xy;
      if (const auto estimate = fuser_.estimateAt(msg.utime)) estimate_xy = estimate->x.head<2>();
      if (const auto observation = gps_.project(msg, &reason, estimate_xy)) {
        fuse(Input::kGps, options_.channels.gps, *observation);
      } else if (!reason.empty()) {
        reject(Input::kGps, options_.channels.gps, reason);
      }  // else: placing the datum
    });
  }
  if (options_.fusion.pose.enabled) {
    bus.subscribe<cairn::pose2_stamped_t>(
        ch.pose, [this](const cairn::pose2_stamped_t& msg) { fuse(Input::kPose, options_.channels.pose, fromMsg(msg)); });
  }
}

void FusionNode::onImu(const cairn::imu_t& msg) {
  const auto mount = mount_yaws_.find(msg.frame_id);
  if (mount != mount_yaws_.end()) imu_.mount_rpy_rad[2] = mount->second;
  fuse(Input::kImu, options_.channels.imu, fromMsg(msg, imu_));
}

void FusionNode::fuse(Input input, const std::string& channel, const Observation& observation) {
  const Outcome outcome = fuser_.process(input, observation);
  if (outcome == Outcome::kRejectedInvalid) rt_.bus().countDropped(channel, fuser_.lastRejection());
  if (outcome == Outcome::kDroppedLate) rt_.bus().countDropped(channel, "older than the delay tolerance");
}

void FusionNode::reject(Input input, const std::string& channel, const std::string& reason) {
  fuser_.reject(input, reason);
  rt_.bus().countDropped(channel, reason);
}

void FusionNode::publishEstimate() {
  const auto estimate = fuser_.estimateAt(rt_.now());
  if (!estimate) return;
  rt_.bus().publish(options_.channels.pose_out, toPoseMsg(*estimate, options_.frame_id, options_.child_frame_id));
  rt_.bus().publish(options_.channels.estimate_out,
                    toEstimateMsg(*estimate, options_.frame_id, options_.child_frame_id, fuser_.filterName()));
}

void FusionNode::publishStatus() {
  rt_.bus().publish(options_.channels.status_out, toStatusMsg(rt_.now(), fuser_, options_.channels));
  std::string state = std::string(fuser_.filterName()) + (fuser_.initialised() ? ", running" : ", waiting for input");
  if (fuser_.resets() > 0) state += ", " + std::to_string(fuser_.resets()) + " resets (last: " + fuser_.lastReset() + ")";
  rt_.setState(state);
}

}  // namespace cairn::fusion
