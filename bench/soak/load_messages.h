#pragma once

// The soak's load: a steady stream of messages on channels nothing in the stack reads,
// shaped like the stack's own traffic (many small commands, scans, a large fragmented
// grid), each message numbered within its channel so that the log can be checked for
// every one (load_ledger.h). The number goes into a field of the message: a twist's vx_mps,
// a scan's or a grid's frame_id ("soak_load/<n>").

#include <cstdint>
#include <string>
#include <vector>

#include "core/time.h"

namespace cairn::soak {

struct LoadChannel {
  std::string channel;
  double rate_hz = 0.0;
};

inline const std::string kLoadTwist = "SOAK_LOAD";       // twist_command_t, 40 bytes
inline const std::string kLoadScan = "SOAK_LOAD_SCAN";   // laser_scan_t of 360 beams, ~5.8 kB
inline const std::string kLoadGrid = "SOAK_LOAD_GRID";   // occupancy_grid_t of 256 x 256 cells, ~66 kB (fragmented)

bool isLoadChannel(const std::string& channel);
// Message n of a load channel, encoded.
std::vector<uint8_t> encodeLoad(const std::string& channel, int64_t n, Utime utime);
// The number of a load message from the log; -1 when it is not one.
int64_t loadNumber(const std::string& channel, const std::vector<uint8_t>& data);

}  // namespace cairn::soak
