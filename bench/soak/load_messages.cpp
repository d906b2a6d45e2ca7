#include "load_messages.h"

#include <cmath>

#include "bus/log_file.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/twist_command_t.hpp"

namespace cairn::soak {
namespace {

const std::string kPrefix = "soak_load/";

template <class Msg> std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

int64_t numberIn(const std::string& frame_id) {
  if (frame_id.rfind(kPrefix, 0) != 0 || frame_id.size() == kPrefix.size()) return -1;
  int64_t n = 0;
  for (size_t i = kPrefix.size(); i < frame_id.size(); ++i) {
    if (frame_id[i] < '0' || frame_id[i] > '9' || n > (INT64_MAX - 9) / 10) return -1;
    n = n * 10 + (frame_id[i] - '0');
  }
  return n;
}

}  // namespace

bool isLoadChannel(const std::string& channel) { return channel == kLoadTwist || channel == kLoadScan || channel == kLoadGrid; }

std::vector<uint8_t> encodeLoad(const std::string& channel, int64_t n, Utime utime) {
  if (channel == kLoadScan) {
    laser_scan_t scan{};
    scan.utime = utime;
    scan.frame_id = kPrefix + std::to_string(n);
    scan.range_max_m = 30.0f;
    scan.num_beams = 360;
    scan.ranges_m.assign(360, 5.0f);
    scan.angles_rad.resize(360);
    for (int i = 0; i < 360; ++i) scan.angles_rad[static_cast<size_t>(i)] = static_cast<float>(i) * 0.0174533f - 3.14159f;
    scan.time_offset_s.assign(360, 0.0f);
    scan.intensities.assign(360, 0.0f);
    return encode(scan);
  }
  if (channel == kLoadGrid) {
    occupancy_grid_t grid{};
    grid.utime = utime;
    grid.frame_id = kPrefix + std::to_string(n);
    grid.resolution_m = 0.05f;
    grid.width = grid.height = 256;
    grid.num_bytes = 256 * 256;
    grid.data.assign(static_cast<size_t>(grid.num_bytes), static_cast<uint8_t>(n));
    return encode(grid);
  }
  twist_command_t twist{};
  twist.utime = utime;
  twist.vx_mps = static_cast<double>(n);
  return encode(twist);
}

int64_t loadNumber(const std::string& channel, const std::vector<uint8_t>& data) {
  if (channel == kLoadScan) {
    laser_scan_t scan;
    return bus::decodeEvent(data, &scan) ? numberIn(scan.frame_id) : -1;
  }
  if (channel == kLoadGrid) {
    occupancy_grid_t grid;
    return bus::decodeEvent(data, &grid) ? numberIn(grid.frame_id) : -1;
  }
  twist_command_t twist{};
  if (!bus::decodeEvent(data, &twist) || !(twist.vx_mps >= 0.0 && twist.vx_mps < 9e15)) return -1;
  const double whole = std::floor(twist.vx_mps);
  return whole == twist.vx_mps ? static_cast<int64_t>(whole) : -1;
}

}  // namespace cairn::soak
