#pragma once

// The frames the page draws the map view from, one per message kind. Every frame names
// the frame_id its data is in, so the page can put it in the map frame and say how.

#include <string>
#include <vector>

#include "cairn/camera_markers_t.hpp"
#include "cairn/goal_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/path_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/sonar_ranges_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/trajectory_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "map_tiles.h"

namespace cairn::dashboard {

std::string scanFrame(const std::string& channel, const cairn::laser_scan_t& scan);
// With the (x, y) covariance and the yaw variance, for the uncertainty ellipse.
std::string poseFrame(const std::string& channel, const cairn::pose2_stamped_t& pose);
std::string pathFrame(const std::string& channel, const cairn::path_t& path);
std::string pathFrame(const std::string& channel, const cairn::trajectory_t& trajectory);
std::string gridInfoFrame(const std::string& channel, const std::string& frame_id, const GridGeometry& geometry,
                          int tile_size);
std::string tileFrame(const std::string& channel, const Tile& tile);
std::string goalFrame(const cairn::goal_t& goal);
std::string plannerFrame(const cairn::planner_status_t& status);
std::string sonarFrame(const cairn::sonar_ranges_t& sonar);
// Each marker's position in the camera's frame, on the ground plane: forward (optical z)
// and left (minus optical x), so that the page places it with the camera's mount.
std::string markersFrame(const cairn::camera_markers_t& markers);
std::string transformsFrame(const std::vector<cairn::static_transform_t>& transforms);
std::string commandFrame(const std::string& channel, const cairn::twist_command_t& command);

}  // namespace cairn::dashboard
