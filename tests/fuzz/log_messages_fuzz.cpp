// The messages that tools decode straight from an LCM log, outside any bus subscription:
// cairn-map-export's (and the benches') last map of a mapper log (processes/localizer
// world_map.cpp) and cairn-trajectory's pose channel (processes/trajectory/pose_log.cpp).
// Every channel of the input log is tried as the map and as the pose channel.

#include <set>
#include <stdexcept>

#include "bus/log_file.h"
#include "fuzz_files.h"
#include "map_in_log.h"
#include "pose_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.lcmlog", data, size);
  std::set<std::string> channels;
  {
    cairn::bus::LogReader reader(path);
    while (auto event = reader.next()) {
      if (channels.size() < 4) channels.insert(event->channel);
    }
  }
  for (const auto& channel : channels) {
    try {
      (void)cairn::localizer::lastMapInLog(path, channel);
    } catch (const std::runtime_error&) {
      // No map on the channel, or a grid whose cells do not decode: refused with the reason.
    }
    (void)cairn::trajectory::readPoseLog(path, channel, channel);
  }
  return 0;
}
