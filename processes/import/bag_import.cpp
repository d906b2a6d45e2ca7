// ROS bag -> bus channels, by message type. Header stamps become utime.

#include <cmath>
#include <map>

#include "importers.h"
#include "io/bag_reader.h"
#include "to_msg.h"

namespace cairn::import {
namespace {

struct FrameTransforms {
  std::map<std::string, std::pair<std::string, Pose2>> parent_of;  // child -> (parent, T_parent_child)

  void add(const io::ros::TfMessage& tf) {
    for (const auto& t : tf) {
      parent_of[t.child_frame_id] = {t.header.frame_id,
                                     Pose2(t.translation.x, t.translation.y, io::ros::yawOf(t.rotation))};
    }
  }
};

bool finitePose(const io::ros::Odometry& odom) {
  const auto& p = odom.position;
  const auto& q = odom.orientation;
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
         std::isfinite(q.w);
}

class BagImport {
 public:
  BagImport(const std::string& path, ImportSink& sink) : path_(path), sink_(sink) {}

  void add(const io::BagMessage& m) {
    const std::string where = io::atByte(path_, m.file_offset) + " (" + m.topic + ")";
    if (m.datatype == "sensor_msgs/LaserScan") {
      io::ros::LaserScan scan;
      if (!decoded(m, where, &scan)) return;
      scan_frame_ = scan.header.frame_id;
      sink_.add("LIDAR_SCAN", toMsg(scan), where);
    } else if (m.datatype == "nav_msgs/Odometry") {
      io::ros::Odometry odom;
      if (!decoded(m, where, &odom)) return;
      if (!finitePose(odom)) return sink_.skips().add("NaN in nav_msgs/Odometry", where);
      sink_.add("ODOM_WHEEL", toMsg(odom), where);
    } else if (m.datatype == "sensor_msgs/Imu") {
      io::ros::Imu imu;
      if (decoded(m, where, &imu)) sink_.add("IMU", toMsg(imu), where);
    } else if (m.datatype == "sensor_msgs/NavSatFix") {
      io::ros::NavSatFix fix;
      if (decoded(m, where, &fix)) sink_.add("GPS", toMsg(fix), where);
    } else if (m.datatype == "tf2_msgs/TFMessage" && m.topic == "/tf_static") {
      io::ros::TfMessage tf;
      if (decoded(m, where, &tf)) static_tf_.add(tf);
    } else {
      sink_.notImported().add(m.topic + " (" + m.datatype + ")", where);
    }
  }

  // base_link -> laser from /tf_static when the bag has it.
  std::optional<Pose2> recordedMount() const {
    const auto it = static_tf_.parent_of.find(scan_frame_);
    if (scan_frame_.empty() || it == static_tf_.parent_of.end() || it->second.first != "base_link") return std::nullopt;
    return it->second.second;
  }
  const std::string& scanFrame() const { return scan_frame_; }

 private:
  template <class T> bool decoded(const io::BagMessage& m, const std::string& where, T* out) {
    if (io::ros::decode(m.data, out)) return true;
    sink_.skips().add("undecodable " + m.datatype, where);
    return false;
  }

  std::string path_;
  ImportSink& sink_;
  FrameTransforms static_tf_;
  std::string scan_frame_;
};

}  // namespace

void importBag(const std::string& path, const ImportSettings& settings, ImportSink& sink, Progress& progress) {
  io::BagReader reader(path);
  BagImport bag(path, sink);
  while (auto message = reader.next()) {
    bag.add(*message);
    progress.update(reader.offset());
  }
  sink.skips().merge(reader.skips());
  if (bag.scanFrame().empty()) return;
  const auto mount = settings.T_base_laser ? settings.T_base_laser : bag.recordedMount();
  if (mount) sink.setMount(mountMsg("base_link", bag.scanFrame(), *mount));
}

}  // namespace cairn::import
