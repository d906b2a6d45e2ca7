#pragma once

// Conversions between bus messages and library types, so that libraries never see
// LCM types and mains stay thin.

#include <string>

#include "cairn/laser_scan_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/pose2_t.hpp"
#include "core/laser_scan.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::bus {

Pose2 fromMsg(const cairn::pose2_t& msg);
cairn::pose2_t toMsg(const Pose2& pose);

Pose2 fromMsg(const cairn::pose2_stamped_t& msg);
cairn::pose2_stamped_t toStampedMsg(Utime utime, const std::string& frame_id, const std::string& child_frame_id,
                                    const Pose2& T_frame_child);

// Fails (returns false) when the array lengths disagree with num_beams.
bool fromMsg(const cairn::laser_scan_t& msg, LaserScan* scan);
cairn::laser_scan_t toMsg(const LaserScan& scan, const std::string& frame_id);

}  // namespace cairn::bus
