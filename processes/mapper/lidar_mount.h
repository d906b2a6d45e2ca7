#pragma once

// The lidar mount T_base_laser of a mapper (graph SLAM, the particle filter, cairn-bench-rbpf),
// so that a log cairn-import wrote needs no config of its own:
// - The config declares one (process.lidar_mount_xyyaw [x, y, yaw]): that one, always. A mount
//   the user wrote (or cairn-calibrate patched in) is a correction of the recorded one; a
//   TF_STATIC that disagrees with it (by more than 1 mm or 1 mrad) is warned about once,
//   naming both, and the config's stands.
// - The config leaves it empty ([]): the static_transform_t on TF_STATIC from base_link to
//   the scans' frame_id, or the only transform from base_link there is, fixed at the first
//   scan that finds one.
// - Neither: every scan is dropped and counted on the scan channel (warned about at the first),
//   until a mount arrives; an offline run that ends without one fails (mapper_node.cpp).

#include <map>
#include <optional>
#include <string>

#include "bus/bus.h"
#include "cairn/static_transform_t.hpp"
#include "core/pose2.h"

namespace cairn::mapper {

class LidarMount {
 public:
  LidarMount(std::optional<Pose2> declared, std::string tf_static_channel);

  // Keeps the base_link children of every transform arriving on the TF_STATIC channel.
  void subscribe(bus::Bus& bus);
  // One TF_STATIC message (subscribe's handler); other parents and non-finite poses are ignored.
  void addStatic(const cairn::static_transform_t& msg);

  // The mount for a scan in frame `frame_id`; nullptr while there is none (the scan is then
  // dropped and counted on `scan_channel`).
  const Pose2* forScan(bus::Bus& bus, const std::string& scan_channel, const std::string& frame_id);

  const std::optional<Pose2>& mount() const { return mount_; }
  bool declared() const { return declared_; }
  long scansWithoutMount() const { return scans_without_mount_; }
  // "process.lidar_mount_xyyaw" or "TF_STATIC (base_link -> laser)"; empty while none.
  const std::string& source() const { return source_; }
  // A TF_STATIC transform that disagreed with the declared mount, for the end-of-run summary.
  const std::optional<Pose2>& disagreeingStatic() const { return disagreeing_; }

  // At the end of a run: logs the mount and where it came from. False (after an error naming
  // both ways to give one) when scans arrived and none was ever found: the run mapped nothing.
  bool reportAtEnd(const std::string& scan_channel) const;

 private:
  // The TF_STATIC transform for `frame_id`: the base_link -> frame_id one, or the only one.
  const Pose2* fromStatic(const std::string& frame_id, std::string* child) const;

  std::string channel_;
  std::optional<Pose2> mount_;
  bool declared_ = false;
  bool compared_ = false;  // the declared mount checked against TF_STATIC
  std::optional<Pose2> disagreeing_;
  std::string source_;
  std::map<std::string, Pose2> base_children_;  // child frame -> T_base_child
  long scans_without_mount_ = 0;
};

// Whether two mounts differ by more than 1 mm or 1 mrad.
bool mountsDiffer(const Pose2& a, const Pose2& b);

}  // namespace cairn::mapper
