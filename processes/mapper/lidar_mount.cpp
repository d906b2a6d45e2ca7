#include "lidar_mount.h"

#include <cmath>
#include <utility>

#include <spdlog/spdlog.h>

#include "core/angles.h"

namespace cairn::mapper {

LidarMount::LidarMount(std::optional<Pose2> declared, std::string tf_static_channel)
    : channel_(std::move(tf_static_channel)), mount_(declared), declared_(declared.has_value()) {
  if (declared_) source_ = "process.lidar_mount_xyyaw";
}

void LidarMount::subscribe(bus::Bus& bus) {
  bus.subscribe<cairn::static_transform_t>(channel_, [this](const cairn::static_transform_t& msg) { addStatic(msg); });
}

void LidarMount::addStatic(const cairn::static_transform_t& msg) {
  if (msg.frame_id != "base_link" || !std::isfinite(msg.x_m) || !std::isfinite(msg.y_m) || !std::isfinite(msg.yaw_rad)) return;
  base_children_[msg.child_frame_id] = Pose2(msg.x_m, msg.y_m, msg.yaw_rad);
}

const Pose2* LidarMount::fromStatic(const std::string& frame_id, std::string* child) const {
  auto it = base_children_.find(frame_id);
  if (it == base_children_.end() && base_children_.size() == 1) it = base_children_.begin();
  if (it == base_children_.end()) return nullptr;
  *child = it->first;
  return &it->second;
}

const Pose2* LidarMount::forScan(bus::Bus& bus, const std::string& scan_channel, const std::string& frame_id) {
  std::string child;
  if (declared_) {
    if (!compared_) {
      if (const Pose2* recorded = fromStatic(frame_id, &child)) {
        compared_ = true;
        if (mountsDiffer(*mount_, *recorded)) {
          disagreeing_ = *recorded;
          spdlog::warn("mapper: process.lidar_mount_xyyaw ({:.4f} m, {:.4f} m, {:.4f} rad) is not {}'s base_link -> {} "
                       "({:.4f} m, {:.4f} m, {:.4f} rad): mapping with the config's (set [] to use {}'s)",
                       mount_->x(), mount_->y(), mount_->yaw(), channel_, child, recorded->x(), recorded->y(),
                       recorded->yaw(), channel_);
        }
      }
    }
    return &*mount_;
  }
  if (mount_) return &*mount_;
  if (const Pose2* recorded = fromStatic(frame_id, &child)) {
    mount_ = *recorded;
    source_ = channel_ + " (base_link -> " + child + ")";
    spdlog::info("mapper: lidar mount T_base_link_{} = ({:.4f} m, {:.4f} m, {:.4f} rad) from {}", child, mount_->x(),
                 mount_->y(), mount_->yaw(), channel_);
    return &*mount_;
  }
  if (scans_without_mount_++ == 0) {
    spdlog::warn("mapper: no lidar mount for {} scans in frame '{}': process.lidar_mount_xyyaw is [] and {} has no "
                 "base_link -> {} transform (yet); they are dropped until one arrives",
                 scan_channel, frame_id, channel_, frame_id);
  }
  bus.countDropped(scan_channel, "no lidar mount yet: process.lidar_mount_xyyaw is empty and " + channel_ +
                                     " has no base_link child");
  return nullptr;
}

bool LidarMount::reportAtEnd(const std::string& scan_channel) const {
  if (mount_) {
    spdlog::info("mapper: lidar mount ({:.4f} m, {:.4f} m, {:.4f} rad) from {}{}", mount_->x(), mount_->y(), mount_->yaw(),
                 source_, disagreeing_ ? " (" + channel_ + " disagreed)" : std::string());
    if (scans_without_mount_ > 0) spdlog::info("mapper: {} scans dropped before the mount arrived", scans_without_mount_);
    return true;
  }
  if (scans_without_mount_ == 0) return true;  // no scan: nothing was lost
  spdlog::error("mapper: no lidar mount: all {} {} scans dropped; set process.lidar_mount_xyyaw: [x, y, yaw] in the "
                "config, or record the base_link -> laser transform on {} (cairn-import writes it)",
                scans_without_mount_, scan_channel, channel_);
  return false;
}

bool mountsDiffer(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm() > 1e-3 || std::abs(angleDiff(a.yaw(), b.yaw())) > 1e-3;
}

}  // namespace cairn::mapper
