#include "table_frames.h"

#include "frame_writer.h"

namespace cairn::dashboard {

std::string channelsFrame(const std::vector<ChannelRow>& rows) {
  FrameWriter frame("channels", 1);
  auto& packer = frame.key("rows");
  packer.pack_array(static_cast<uint32_t>(rows.size()));
  for (const auto& r : rows) {
    packer.pack_map(6);
    put(packer, "channel", r.channel);
    put(packer, "type", r.type);
    put(packer, "count", r.count);
    put(packer, "hz", r.rate_hz);
    put(packer, "kBps", r.bandwidth_kbps);
    put(packer, "age_s", r.age_s);
  }
  return frame.str();
}

std::string processesFrame(const std::vector<cairn::pm_deputy_info_t>& deputies,
                           const std::map<std::string, std::string>& hosts) {
  FrameWriter frame("processes", 1);
  uint32_t n = 0;
  for (const auto& d : deputies) n += static_cast<uint32_t>(d.commands.size());
  auto& packer = frame.key("rows");
  packer.pack_array(n);
  for (const auto& d : deputies) {
    for (const auto& c : d.commands) {
      const auto host = hosts.find(c.name);
      packer.pack_map(9);
      put(packer, "name", c.name);
      put(packer, "host", host != hosts.end() ? host->second : d.host);
      put(packer, "state", c.state);
      put(packer, "pid", c.pid);
      put(packer, "exit_code", c.exit_code);
      put(packer, "restarts", c.restarts);
      put(packer, "cpu", c.cpu_percent);
      put(packer, "rss_mb", static_cast<double>(c.rss_bytes) / 1e6);
      put(packer, "error", c.last_error);
    }
  }
  return frame.str();
}

std::string statusFrame(const std::vector<cairn::process_status_t>& statuses) {
  FrameWriter frame("status", 1);
  auto& packer = frame.key("rows");
  packer.pack_array(static_cast<uint32_t>(statuses.size()));
  for (const auto& s : statuses) {
    int64_t dropped = 0, errors = 0;
    for (const auto& c : s.channels) {
      dropped += c.dropped;
      errors += c.decode_errors + c.handler_errors;
    }
    packer.pack_map(5);
    put(packer, "name", s.name);
    put(packer, "state", s.state);
    put(packer, "uptime_s", s.uptime_s);
    put(packer, "dropped", dropped);
    put(packer, "errors", errors);
  }
  return frame.str();
}

std::string fusionFrame(const cairn::fusion_status_t& status) {
  FrameWriter frame("fusion", 3);
  frame.field("filter", status.filter).field("resets", status.resets);
  auto& packer = frame.key("inputs");
  packer.pack_array(static_cast<uint32_t>(status.inputs.size()));
  for (const auto& i : status.inputs) {
    packer.pack_map(5);
    put(packer, "input", i.input);
    put(packer, "fused", i.fused);
    put(packer, "rejected", i.rejected_gate + i.rejected_invalid + i.dropped_late);
    put(packer, "nis", i.mean_nis);
    put(packer, "nis_per_dof", i.mean_nis_per_dof);
  }
  return frame.str();
}

std::string slamFrame(const cairn::slam_status_t& s) {
  return FrameWriter("slam", 7)
      .field("algorithm", s.algorithm)
      .field("scans", s.num_scans)
      .field("nodes", s.num_nodes)
      .field("submaps", s.num_submaps)
      .field("loop_closures", s.num_loop_closures)
      .field("optimizations", s.num_optimizations)
      .field("latency_p99_ms", 1e3 * s.local_slam_latency_p99_s)
      .str();
}

}  // namespace cairn::dashboard
