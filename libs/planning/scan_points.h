#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/laser_scan.h"
#include "core/pose2.h"

namespace cairn::planning {

// The valid returns of a scan within max_range_m as points in base_link, given the
// lidar mount T_base_laser.
std::vector<Eigen::Vector2d> scanPoints(const LaserScan& scan, const Pose2& T_base_laser, double max_range_m);

}  // namespace cairn::planning
