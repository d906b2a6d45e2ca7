// CARMEN log -> LIDAR_SCAN (front laser), LIDAR_SCAN_REAR, ODOM_WHEEL. ipc_timestamp
// becomes utime. Logs without ODOM lines get ODOM_WHEEL from the laser lines' odometry.

#include <algorithm>

#include "importers.h"
#include "io/carmen_reader.h"
#include "io/tokens.h"
#include "to_msg.h"

namespace cairn::import {
namespace {

struct StampedLaser {
  io::CarmenLaser laser;
  std::string where;
};

class CarmenImport {
 public:
  explicit CarmenImport(ImportSink& sink) : sink_(sink) {}

  void add(io::CarmenRecord&& record, const std::string& where) {
    if (auto* laser = std::get_if<io::CarmenLaser>(&record)) {
      // Before anything is derived from it (the mount, the no-return code of every line).
      const std::string problem = implausibleLaser(*laser);
      if (!problem.empty()) return sink_.dropImplausible(laser->rear ? "LIDAR_SCAN_REAR" : "LIDAR_SCAN", where, problem);
      if (!laser->rear && laser->has_poses && !T_base_laser_) {
        T_base_laser_ = laser->T_odom_base.inverse() * laser->T_odom_laser;
      }
      if (laser->max_range_m <= 0) {
        for (double r : laser->ranges_m) max_reading_ = std::max(max_reading_, r);
      }
      lasers_.push_back({std::move(*laser), where});
    } else if (auto* odom = std::get_if<io::CarmenOdom>(&record)) {
      odoms_.push_back({toMsg(*odom), where});
    } else if (auto* param = std::get_if<io::CarmenParam>(&record)) {
      if (param->name == "robot_frontlaser_offset") param_front_offset_ = io::parseFinite(param->value);
    }
  }

  void finish(const ImportSettings& settings, ImportSink& sink) {
    // Lines without a maximum range (FLASER) mark no return with their largest value.
    const auto no_return_max = static_cast<float>(max_reading_ - 0.01);
    for (const auto& [laser, where] : lasers_) {
      const float range_max = laser.max_range_m > 0 ? static_cast<float>(laser.max_range_m) : no_return_max;
      sink.add(laser.rear ? "LIDAR_SCAN_REAR" : "LIDAR_SCAN", toMsg(laser, range_max), where);
    }
    if (odoms_.empty()) {
      for (const auto& [laser, where] : lasers_) {
        if (laser.rear || !laser.has_poses) continue;
        sink.add("ODOM_WHEEL", odomMsg(secondsToPlausibleUtime(laser.stamp.ipc_s), laser.T_odom_base, 0.0, 0.0), where);
      }
    }
    for (const auto& [odom, where] : odoms_) sink.add("ODOM_WHEEL", odom, where);
    if (lasers_.empty()) return;
    std::optional<Pose2> mount = settings.T_base_laser ? settings.T_base_laser : T_base_laser_;
    if (!mount && param_front_offset_) mount = Pose2(*param_front_offset_, 0.0, 0.0);
    if (mount) sink.setMount(mountMsg("base_link", "laser", *mount));
  }

 private:
  static std::string implausibleLaser(const io::CarmenLaser& laser) {
    std::string problem = implausibleRanges(laser.ranges_m);
    if (problem.empty() && laser.has_poses) problem = implausiblePose("laser pose", laser.T_odom_laser);
    if (problem.empty() && laser.has_poses) problem = implausiblePose("robot pose", laser.T_odom_base);
    return problem;
  }

  ImportSink& sink_;
  std::vector<StampedLaser> lasers_;
  std::vector<std::pair<cairn::wheel_odometry_t, std::string>> odoms_;
  std::optional<Pose2> T_base_laser_;
  std::optional<double> param_front_offset_;
  double max_reading_ = 0.0;
};

}  // namespace

void importCarmen(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress) {
  io::CarmenReader reader(path);
  CarmenImport carmen(sink);
  while (auto record = reader.next()) {
    carmen.add(std::move(*record), io::atLine(path, reader.lineNumber()));
    progress.update(reader.bytesRead());
  }
  sink.skips().merge(reader.skips());
  carmen.finish(settings, sink);
}

}  // namespace cairn::import
