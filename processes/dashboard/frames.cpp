#include "frames.h"

#include "core/time.h"
#include "frame_writer.h"

namespace cairn::dashboard {

std::string scanFrame(const std::string& channel, const cairn::laser_scan_t& scan) {
  return FrameWriter("scan", 6)
      .field("channel", channel)
      .field("frame", scan.frame_id)
      .field("utime", scan.utime)
      .field("range_max_m", scan.range_max_m)
      .numbers("ranges", scan.ranges_m)
      .numbers("angles", scan.angles_rad)
      .str();
}

std::string poseFrame(const std::string& channel, const cairn::pose2_stamped_t& pose) {
  const double* c = pose.covariance;
  return FrameWriter("pose", 10)
      .field("channel", channel)
      .field("frame", pose.frame_id)
      .field("child", pose.child_frame_id)
      .field("utime", pose.utime)
      .field("x", pose.x_m)
      .field("y", pose.y_m)
      .field("yaw", pose.yaw_rad)
      .field("cxx", c[0])
      .field("cxy", c[1])
      .field("cyy", c[4])
      .str();
}

namespace {
template <class Poses> std::string pathOf(const std::string& channel, const std::string& frame_id, Utime utime,
                                          const Poses& poses) {
  std::vector<float> xs, ys, yaws;
  for (const auto& p : poses) {
    xs.push_back(static_cast<float>(p.x_m));
    ys.push_back(static_cast<float>(p.y_m));
    yaws.push_back(static_cast<float>(p.yaw_rad));
  }
  return FrameWriter("path", 6)
      .field("channel", channel)
      .field("frame", frame_id)
      .field("utime", utime)
      .numbers("xs", xs)
      .numbers("ys", ys)
      .numbers("yaws", yaws)
      .str();
}
}  // namespace

std::string pathFrame(const std::string& channel, const cairn::path_t& path) {
  return pathOf(channel, path.frame_id, path.utime, path.poses);
}
std::string pathFrame(const std::string& channel, const cairn::trajectory_t& trajectory) {
  return pathOf(channel, trajectory.frame_id, trajectory.utime, trajectory.poses);
}

std::string gridInfoFrame(const std::string& channel, const std::string& frame_id, const GridGeometry& g,
                          int tile_size) {
  return FrameWriter("grid_info", 8)
      .field("channel", channel)
      .field("frame", frame_id)
      .field("width", g.width)
      .field("height", g.height)
      .field("resolution", g.resolution_m)
      .field("origin_x", g.origin_x_m)
      .field("origin_y", g.origin_y_m)
      .field("tile", tile_size)
      .str();
}

std::string tileFrame(const std::string& channel, const Tile& tile) {
  return FrameWriter("tile", 6)
      .field("channel", channel)
      .field("tx", tile.tx)
      .field("ty", tile.ty)
      .field("w", tile.width)
      .field("h", tile.height)
      .bytes("cells", tile.cells.data(), tile.cells.size())
      .str();
}

std::string goalFrame(const cairn::goal_t& goal) {
  return FrameWriter("goal", 7)
      .field("utime", goal.utime)
      .field("frame", goal.frame_id)
      .field("x", goal.x_m)
      .field("y", goal.y_m)
      .field("has_yaw", goal.has_yaw)
      .field("yaw", goal.yaw_rad)
      .field("tolerance", goal.tolerance_m)
      .str();
}

std::string plannerFrame(const cairn::planner_status_t& s) {
  return FrameWriter("planner", 12)
      .field("utime", s.utime)
      .field("state", s.state)
      .field("reason", s.reason)
      .field("plan_status", s.plan_status)
      .field("planner", s.planner)
      .field("plan_time_s", s.plan_time_s)
      .field("path_length_m", s.path_length_m)
      .field("distance_to_goal_m", s.distance_to_goal_m)
      .field("replans", s.replans)
      .field("goals_accepted", s.goals_accepted)
      .field("goals_rejected", s.goals_rejected)
      .field("active", s.active)
      .str();
}

std::string sonarFrame(const cairn::sonar_ranges_t& s) {
  return FrameWriter("sonar", 8)
      .field("utime", s.utime)
      .field("range_min_m", s.range_min_m)
      .field("range_max_m", s.range_max_m)
      .field("fov", s.fov_rad)
      .numbers("ranges", s.ranges_m)
      .numbers("angles", s.angle_rad)
      .numbers("xs", s.x_m)
      .numbers("ys", s.y_m)
      .str();
}

std::string markersFrame(const cairn::camera_markers_t& m) {
  FrameWriter frame("markers", 5);
  frame.field("utime", m.utime).field("image_utime", m.image_utime).field("frame", m.frame_id).field("status", m.status);
  auto& packer = frame.key("markers");
  uint32_t n = 0;
  for (const auto& marker : m.markers) n += marker.pose_valid ? 1 : 0;
  packer.pack_array(n);
  for (const auto& marker : m.markers) {
    if (!marker.pose_valid) continue;
    packer.pack_map(4);
    put(packer, "id", marker.id);
    put(packer, "known", marker.known);
    put(packer, "forward", marker.tvec_camera_marker_m[2]);
    put(packer, "left", -marker.tvec_camera_marker_m[0]);
  }
  return frame.str();
}

std::string transformsFrame(const std::vector<cairn::static_transform_t>& transforms) {
  FrameWriter frame("tf", 1);
  auto& packer = frame.key("transforms");
  packer.pack_array(static_cast<uint32_t>(transforms.size()));
  for (const auto& t : transforms) {
    packer.pack_map(5);
    put(packer, "parent", t.frame_id);
    put(packer, "child", t.child_frame_id);
    put(packer, "x", t.x_m);
    put(packer, "y", t.y_m);
    put(packer, "yaw", t.yaw_rad);
  }
  return frame.str();
}

std::string commandFrame(const std::string& channel, const cairn::twist_command_t& command) {
  return FrameWriter("cmd", 4)
      .field("channel", channel)
      .field("utime", command.utime)
      .field("vx", command.vx_mps)
      .field("wz", command.yaw_rate_radps)
      .str();
}

}  // namespace cairn::dashboard
