#include "log_input.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "bus/log_file.h"
#include "cairn/imu_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"

namespace cairn::calibrate {
namespace {

// With the schema walk first (bus::decodeEvent): a malformed event claiming a huge array
// is counted as bad, never allocated.
template <class Msg> bool decode(const bus::LogEvent& event, Msg* msg) { return bus::decodeEvent(event.data, msg); }

}  // namespace

LogInput readLogInput(const std::string& path, const ChannelOptions& channels, const std::string& scan_channel,
                      const std::string& odometry_channel, const sensors::DiffDriveParameters& declared) {
  LogInput in;
  calib::TickAccumulator ticks(declared);
  calib::OdometryAccumulator odometry(declared.track_width_m);
  std::vector<calib::WheelSample> from_ticks, from_odometry;
  double shift_sum = 0.0;
  bus::LogReader reader(path);
  while (auto event = reader.next()) {
    if (event->channel == channels.ticks) {
      cairn::wheel_ticks_t msg{};
      if (!decode(*event, &msg)) { ++in.bad_messages; continue; }
      ticks.add(msg.utime, msg.left_ticks, msg.right_ticks, &from_ticks, &in.bad_messages);
    } else if (event->channel == odometry_channel) {
      cairn::wheel_odometry_t msg{};
      if (!decode(*event, &msg)) { ++in.bad_messages; continue; }
      odometry.add(msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad), &from_odometry, &in.bad_messages);
    } else if (event->channel == channels.imu) {
      cairn::imu_t msg{};
      if (!decode(*event, &msg) || !std::isfinite(msg.angular_velocity_radps[2])) { ++in.bad_messages; continue; }
      in.data.gyro.push_back({msg.utime, msg.angular_velocity_radps[2]});
    } else if (event->channel == channels.ground_truth) {
      cairn::pose2_stamped_t msg{};
      if (!decode(*event, &msg)) { ++in.bad_messages; continue; }
      if (!in.data.ground_truth.empty() && msg.utime <= in.data.ground_truth.back().utime) { ++in.bad_messages; continue; }
      in.data.ground_truth.push_back({msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad)});
    } else if (event->channel == scan_channel) {
      cairn::laser_scan_t msg{};
      if (!decode(*event, &msg) || msg.time_offset_s.size() != static_cast<size_t>(msg.num_beams)) {
        ++in.bad_messages;
        continue;
      }
      ++in.scans;
      LaserScan scan;
      scan.utime = msg.utime;
      scan.range_min_m = msg.range_min_m;
      scan.range_max_m = msg.range_max_m;
      scan.ranges_m = msg.ranges_m;
      scan.angles_rad = msg.angles_rad;
      in.data.scans.push_back(std::move(scan));
      if (msg.num_beams > 0) {
        shift_sum += std::accumulate(msg.time_offset_s.begin(), msg.time_offset_s.end(), 0.0) / msg.num_beams;
        in.has_beam_times = in.has_beam_times || std::any_of(msg.time_offset_s.begin(), msg.time_offset_s.end(),
                                                             [](float t) { return t != 0.0f; });
      }
    }
  }
  in.bad_messages += static_cast<int>(reader.problems().size());
  const bool use_ticks = channels.wheel_source == "ticks" || (channels.wheel_source == "auto" && from_ticks.size() > 1);
  in.wheel_source = use_ticks ? "ticks" : "odometry";
  in.data.wheels = use_ticks ? std::move(from_ticks) : std::move(from_odometry);
  if (in.data.wheels.size() < 2) {
    throw std::runtime_error(path + ": no wheel data on " + (use_ticks ? channels.ticks : odometry_channel));
  }
  if (in.scans > 0) in.scan_time_shift_s = shift_sum / in.scans;
  return in;
}

}  // namespace cairn::calibrate
