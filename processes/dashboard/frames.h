#pragma once

// The frames the page draws from: msgpack maps with a "t" (type) field. Float arrays
// travel as little-endian float32 bytes, so the page reads them with a Float32Array.

#include <string>
#include <vector>

#include "cairn/fusion_status_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/path_t.hpp"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/trajectory_t.hpp"
#include "channel_meter.h"
#include "map_tiles.h"

namespace cairn::dashboard {

std::string scanFrame(const cairn::laser_scan_t& scan);
std::string poseFrame(const std::string& channel, const cairn::pose2_stamped_t& pose);
std::string pathFrame(const std::string& channel, const cairn::path_t& path);
std::string pathFrame(const std::string& channel, const cairn::trajectory_t& trajectory);
std::string mapInfoFrame(const GridGeometry& geometry, int tile_size);
std::string tileFrame(const Tile& tile);
std::string channelsFrame(const std::vector<ChannelRow>& rows);
std::string processesFrame(const std::vector<cairn::pm_deputy_info_t>& deputies);
std::string statusFrame(const std::vector<cairn::process_status_t>& statuses);
std::string fusionFrame(const cairn::fusion_status_t& status);
std::string slamFrame(const cairn::slam_status_t& status);

}  // namespace cairn::dashboard
