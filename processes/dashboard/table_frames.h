#pragma once

// The frames of the page's tables: channels (as lcm-spy shows them), processes (as the
// procman deputies report them), process status, fusion and SLAM.

#include <map>
#include <string>
#include <vector>

#include "cairn/fusion_status_t.hpp"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "channel_meter.h"

namespace cairn::dashboard {

std::string channelsFrame(const std::vector<ChannelRow>& rows);
// `hosts` maps a command to the host its orders name (a deputy that serves every host,
// as cairn-procman up's does, reports "*"); the deputy's own name where it has none.
std::string processesFrame(const std::vector<cairn::pm_deputy_info_t>& deputies,
                           const std::map<std::string, std::string>& hosts);
std::string statusFrame(const std::vector<cairn::process_status_t>& statuses);
std::string fusionFrame(const cairn::fusion_status_t& status);
std::string slamFrame(const cairn::slam_status_t& status);

}  // namespace cairn::dashboard
