#include "log_rewrite.h"

#include <algorithm>
#include <cmath>

#include "bus/log_file.h"
#include "bus/msg_conversion.h"
#include "calib/deskew.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/wheel_odometry_t.hpp"

namespace cairn::calibrate {
namespace {

template <class Msg> std::vector<uint8_t> encode(const Msg& msg) {
  std::vector<uint8_t> data(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(data.data(), 0, static_cast<int>(data.size()));
  return data;
}

cairn::wheel_odometry_t odometryMsg(const io::StampedPose& p, const io::StampedPose* previous) {
  cairn::wheel_odometry_t msg{};
  msg.utime = p.utime;
  msg.frame_id = "odom";
  msg.child_frame_id = "base_link";
  msg.x_m = p.pose.x();
  msg.y_m = p.pose.y();
  msg.yaw_rad = p.pose.yaw();
  if (previous && p.utime > previous->utime) {
    const Eigen::Vector3d xi = previous->pose.between(p.pose).log();
    const double dt = utimeToSeconds(p.utime - previous->utime);
    msg.vx_mps = xi.x() / dt;
    msg.yaw_rate_radps = xi.z() / dt;
  }
  return msg;
}

}  // namespace

int64_t rewriteLog(RewriteRequest& request) {
  std::vector<bus::LogEvent> events;
  bus::LogReader reader(request.input);
  const Utime shift = secondsToUtime(request.scan_shift_s);
  sensors::PoseSource odometry;
  if (request.deskew) {
    for (const auto& p : request.odometry) odometry.add(p.utime, p.pose);
  }
  const bool correct_ranges = request.range_scale != 1.0 || request.range_bias_m != 0.0;
  auto correct = [&](LaserScan* scan, bool undo) {
    for (size_t i = 0; i < scan->size(); ++i) {
      float& r = scan->ranges_m[i];
      if (!std::isfinite(r)) continue;
      r = static_cast<float>(undo ? r * request.range_scale + request.range_bias_m
                                  : (r - request.range_bias_m) / request.range_scale);
    }
  };
  while (auto event = reader.next()) {
    if (event->channel == request.odometry_channel) continue;
    if (event->channel == request.scan_channel && (shift != 0 || request.deskew || correct_ranges)) {
      cairn::laser_scan_t msg{};
      if (!bus::decodeEvent(event->data, &msg)) continue;  // the mapper would drop it too
      LaserScan scan;
      if ((request.deskew || correct_ranges) && bus::fromMsg(msg, &scan)) {
        const Utime stamp = scan.utime;
        if (correct_ranges) correct(&scan, false);
        double mid_sweep_s = request.mid_sweep_s;
        if (request.sweep_s != 0.0 && scan.size() > 1 &&
            std::all_of(scan.time_offset_s.begin(), scan.time_offset_s.end(), [](float t) { return t == 0.0f; })) {
          for (size_t i = 0; i < scan.size(); ++i) {
            scan.time_offset_s[i] = static_cast<float>(request.sweep_s * static_cast<double>(i) / (scan.size() - 1));
          }
          mid_sweep_s = 0.5 * request.sweep_s;
        }
        const bool deskewed = request.deskew && calib::deskewToMidSweep(&scan, odometry, request.T_base_laser, mid_sweep_s,
                                                                        mid_sweep_s - request.scan_shift_s);
        if (!deskewed) {
          scan.utime += shift;
          if (request.deskew) ++request.deskew_failures;
        }
        msg = bus::toMsg(scan, msg.frame_id);
        if (deskewed && request.deskewed_scans) {
          request.deskewed_scans->push_back(std::move(scan));
          request.deskewed_scans->back().utime = stamp;
          if (correct_ranges) correct(&request.deskewed_scans->back(), true);
        }
      } else {
        msg.utime += shift;
      }
      event->utime += shift;
      event->data = encode(msg);
    }
    events.push_back(std::move(*event));
  }
  for (size_t i = 0; i < request.odometry.size(); ++i) {
    bus::LogEvent e;
    e.utime = request.odometry[i].utime;
    e.channel = request.odometry_channel;
    e.data = encode(odometryMsg(request.odometry[i], i > 0 ? &request.odometry[i - 1] : nullptr));
    events.push_back(std::move(e));
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const bus::LogEvent& a, const bus::LogEvent& b) { return a.utime < b.utime; });
  bus::LogWriter writer(request.output);
  for (const auto& e : events) writer.write(e.utime, e.channel, e.data.data(), e.data.size());
  writer.flush();
  return writer.eventsWritten();
}

}  // namespace cairn::calibrate
