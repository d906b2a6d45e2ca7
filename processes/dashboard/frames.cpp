#include "frames.h"

#include <cstring>

#include <msgpack.hpp>

namespace cairn::dashboard {
namespace {

// A msgpack map being written: key/value pairs, counted up front by the caller.
class Frame {
 public:
  Frame(const char* type, uint32_t fields) : packer_(&buffer_) {
    packer_.pack_map(fields + 1);
    field("t", std::string(type));
  }
  template <class T> Frame& field(const char* key, const T& value) {
    packer_.pack(std::string(key));
    packer_.pack(value);
    return *this;
  }
  Frame& floats(const char* key, const std::vector<float>& values) {
    packer_.pack(std::string(key));
    const auto bytes = static_cast<uint32_t>(values.size() * sizeof(float));
    packer_.pack_bin(bytes);
    packer_.pack_bin_body(reinterpret_cast<const char*>(values.data()), bytes);
    return *this;
  }
  msgpack::packer<msgpack::sbuffer>& packer() { return packer_; }
  std::string str() const { return std::string(buffer_.data(), buffer_.size()); }

 private:
  msgpack::sbuffer buffer_;
  msgpack::packer<msgpack::sbuffer> packer_;
};

template <class T> void put(msgpack::packer<msgpack::sbuffer>& packer, const char* key, const T& value) {
  packer.pack(std::string(key));
  packer.pack(value);
}

}  // namespace

std::string scanFrame(const cairn::laser_scan_t& scan) {
  return Frame("scan", 4)
      .field("utime", scan.utime)
      .field("range_max_m", scan.range_max_m)
      .floats("ranges", scan.ranges_m)
      .floats("angles", scan.angles_rad)
      .str();
}

std::string poseFrame(const std::string& channel, const cairn::pose2_stamped_t& pose) {
  return Frame("pose", 6)
      .field("channel", channel)
      .field("frame", pose.frame_id)
      .field("utime", pose.utime)
      .field("x", pose.x_m)
      .field("y", pose.y_m)
      .field("yaw", pose.yaw_rad)
      .str();
}

namespace {
template <class Poses> std::string pathOf(const std::string& channel, const Poses& poses) {
  std::vector<float> xs, ys;
  for (const auto& p : poses) {
    xs.push_back(static_cast<float>(p.x_m));
    ys.push_back(static_cast<float>(p.y_m));
  }
  return Frame("path", 3).field("channel", channel).floats("xs", xs).floats("ys", ys).str();
}
}  // namespace

std::string pathFrame(const std::string& channel, const cairn::path_t& path) { return pathOf(channel, path.poses); }
std::string pathFrame(const std::string& channel, const cairn::trajectory_t& trajectory) {
  return pathOf(channel, trajectory.poses);
}

std::string mapInfoFrame(const GridGeometry& g, int tile_size) {
  return Frame("map_info", 6)
      .field("width", g.width)
      .field("height", g.height)
      .field("resolution", g.resolution_m)
      .field("origin_x", g.origin_x_m)
      .field("origin_y", g.origin_y_m)
      .field("tile", tile_size)
      .str();
}

std::string tileFrame(const Tile& tile) {
  Frame frame("tile", 5);
  frame.field("tx", tile.tx).field("ty", tile.ty).field("w", tile.width).field("h", tile.height);
  frame.packer().pack(std::string("cells"));
  frame.packer().pack_bin(static_cast<uint32_t>(tile.cells.size()));
  frame.packer().pack_bin_body(reinterpret_cast<const char*>(tile.cells.data()), static_cast<uint32_t>(tile.cells.size()));
  return frame.str();
}

std::string channelsFrame(const std::vector<ChannelRow>& rows) {
  Frame frame("channels", 1);
  frame.packer().pack(std::string("rows"));
  frame.packer().pack_array(static_cast<uint32_t>(rows.size()));
  for (const auto& r : rows) {
    frame.packer().pack_map(5);
    put(frame.packer(), "channel", r.channel);
    put(frame.packer(), "count", r.count);
    put(frame.packer(), "hz", r.rate_hz);
    put(frame.packer(), "kBps", r.bandwidth_kbps);
    put(frame.packer(), "age_s", r.age_s);
  }
  return frame.str();
}

std::string processesFrame(const std::vector<cairn::pm_deputy_info_t>& deputies) {
  Frame frame("processes", 1);
  uint32_t n = 0;
  for (const auto& d : deputies) n += static_cast<uint32_t>(d.commands.size());
  frame.packer().pack(std::string("rows"));
  frame.packer().pack_array(n);
  for (const auto& d : deputies) {
    for (const auto& c : d.commands) {
      frame.packer().pack_map(8);
      put(frame.packer(), "name", c.name);
      put(frame.packer(), "host", d.host);
      put(frame.packer(), "state", c.state);
      put(frame.packer(), "pid", c.pid);
      put(frame.packer(), "restarts", c.restarts);
      put(frame.packer(), "cpu", c.cpu_percent);
      put(frame.packer(), "rss_mb", static_cast<double>(c.rss_bytes) / 1e6);
      put(frame.packer(), "error", c.last_error);
    }
  }
  return frame.str();
}

std::string statusFrame(const std::vector<cairn::process_status_t>& statuses) {
  Frame frame("status", 1);
  frame.packer().pack(std::string("rows"));
  frame.packer().pack_array(static_cast<uint32_t>(statuses.size()));
  for (const auto& s : statuses) {
    int64_t dropped = 0, errors = 0;
    for (const auto& c : s.channels) {
      dropped += c.dropped;
      errors += c.decode_errors + c.handler_errors;
    }
    frame.packer().pack_map(5);
    put(frame.packer(), "name", s.name);
    put(frame.packer(), "state", s.state);
    put(frame.packer(), "uptime_s", s.uptime_s);
    put(frame.packer(), "dropped", dropped);
    put(frame.packer(), "errors", errors);
  }
  return frame.str();
}

std::string fusionFrame(const cairn::fusion_status_t& status) {
  Frame frame("fusion", 3);
  frame.field("filter", status.filter).field("resets", status.resets);
  frame.packer().pack(std::string("inputs"));
  frame.packer().pack_array(static_cast<uint32_t>(status.inputs.size()));
  for (const auto& i : status.inputs) {
    frame.packer().pack_map(5);
    put(frame.packer(), "input", i.input);
    put(frame.packer(), "fused", i.fused);
    put(frame.packer(), "rejected", i.rejected_gate + i.rejected_invalid + i.dropped_late);
    put(frame.packer(), "nis", i.mean_nis);
    put(frame.packer(), "nis_per_dof", i.mean_nis_per_dof);
  }
  return frame.str();
}

std::string slamFrame(const cairn::slam_status_t& s) {
  return Frame("slam", 7)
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
