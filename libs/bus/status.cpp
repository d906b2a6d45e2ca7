#include "bus/status.h"

namespace cairn::bus {

cairn::process_status_t makeProcessStatus(const Bus& bus, const std::string& name, const std::string& host, int pid,
                                          bool offline, double uptime_s, const std::string& state) {
  cairn::process_status_t status;
  status.utime = bus.now();
  status.name = name;
  status.host = host;
  status.pid = pid;
  status.offline = offline;
  status.uptime_s = uptime_s;
  status.state = state;
  for (const ChannelStats& stats : bus.stats()) {
    cairn::channel_status_t channel;
    channel.channel = stats.channel;
    channel.received = stats.received;
    channel.published = stats.published;
    channel.decode_errors = stats.decode_errors;
    channel.handler_errors = stats.handler_errors;
    channel.dropped = stats.dropped;
    channel.rejected_non_finite = stats.rejected_non_finite;
    channel.rejected_stamp = stats.rejected_stamp;
    channel.clock_jumps = stats.clock_jumps;
    channel.last_problem = stats.last_problem;
    channel.latency_mean_s = stats.latencyMean();
    channel.latency_max_s = stats.latency_max_s;
    status.channels.push_back(channel);
  }
  status.num_channels = static_cast<int32_t>(status.channels.size());
  return status;
}

}  // namespace cairn::bus
