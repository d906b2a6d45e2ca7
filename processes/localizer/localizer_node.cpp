#include "localizer_node.h"

#include <memory>

#include <spdlog/spdlog.h>

#include "bus/admit_odometry.h"
#include "bus/grid_conversion.h"
#include "bus/msg_conversion.h"
#include "cairn/wheel_odometry_t.hpp"
#include "localizer_messages.h"
#include "odometry_buffer.h"

namespace cairn::localizer {
namespace {

struct State {
  explicit State(const LocalizerProcessOptions& o)
      : options(o), odometry(o.process.max_odometry_gap_s) {}
  LocalizerProcessOptions options;
  std::unique_ptr<localization::Localizer> localizer;
  OdometryBuffer odometry;
  OdometryGate odometry_gate;
  Utime last_scan_utime = 0;
  cairn::occupancy_grid_t map_msg;  // the loaded map, compressed once (its stamp set at each send)
  long num_map_sends = 0;
  std::string last_state;
  localization::BeamCounts beams_total;
};

std::string stateName(const State& state) { return localization::toString(state.localizer->status().state); }

void publishStatus(bus::Runtime& rt, State& state) {
  const std::string& channel = state.options.process.status_channel;
  const std::string name = stateName(state);
  const auto status = state.localizer->status();
  rt.bus().publish(channel, toStatusMsg(rt.now(), state.localizer->algorithm(), name, status,
                                        state.localizer->estimate()));
  rt.setState(name + ", " + std::to_string(status.num_particles) + " particles, score " + std::to_string(status.score));
  state.last_state = name;
}

// The loaded map on map_channel: live at start and every map_period_s; offline once.
void publishMap(bus::Runtime& rt, State& state) {
  if (state.options.process.map_channel.empty() || (rt.offline() && state.num_map_sends > 0)) return;
  state.map_msg.utime = rt.now();
  rt.bus().publish(state.options.process.map_channel, state.map_msg);
  ++state.num_map_sends;
}

void onScan(bus::Runtime& rt, State& state, const cairn::laser_scan_t& msg) {
  const auto& p = state.options.process;
  if (msg.utime <= state.last_scan_utime) {
    rt.bus().countDropped(p.scan_channel, "scan stamp not after the previous one");
    return;
  }
  LaserScan scan;
  if (!bus::fromMsg(msg, &scan)) {
    rt.bus().countDropped(p.scan_channel, "beam arrays disagree with num_beams");
    return;
  }
  const auto T_odom_base = state.odometry.at(msg.utime);
  if (!T_odom_base) {
    rt.bus().countDropped(p.scan_channel, "no odometry at the scan stamp");
    return;
  }
  state.last_scan_utime = msg.utime;
  localization::BeamCounts counts;
  const auto beams = localization::selectBeams(scan, p.lidar_mount_xyyaw.pose(), state.options.localizer.beams, &counts);
  state.beams_total.valid += counts.valid;
  state.beams_total.no_return += counts.no_return;
  state.beams_total.invalid += counts.invalid;
  state.localizer->addScan(msg.utime, *T_odom_base, beams);
  const auto estimate = state.localizer->estimate();
  if (estimate.valid) {
    rt.bus().publish(p.pose_channel, toPoseMsg(estimate));
    rt.bus().publish(p.correction_channel, toCorrectionMsg(estimate));
  }
  if (stateName(state) != state.last_state) publishStatus(rt, state);
}

void onOdometry(bus::Runtime& rt, State& state, Utime utime, const Pose2& T_odom_base) {
  if (!bus::admitOdometry(rt.bus(), state.odometry_gate, state.options.process.odometry_channel, utime, T_odom_base)) return;
  if (!state.odometry.add(utime, T_odom_base)) {
    rt.bus().countDropped(state.options.process.odometry_channel, "odometry not finite or out of order");
  }
}

void onInitialPose(bus::Runtime& rt, State& state, const cairn::pose2_stamped_t& msg) {
  const auto& s = state.options.process.initial_sigma_xyyaw;
  const Pose2 pose(msg.x_m, msg.y_m, msg.yaw_rad);  // NaN stays NaN: the localizer rejects it
  if (!state.localizer->setInitialPose(pose, initialCovariance(msg, Eigen::Vector3d(s[0], s[1], s[2])))) {
    rt.bus().countDropped(state.options.process.initial_pose_channel, state.localizer->status().last_problem);
    spdlog::warn("localizer: {}", state.localizer->status().last_problem);
  } else {
    spdlog::info("localizer: initial pose ({:.2f}, {:.2f}, {:.2f})", msg.x_m, msg.y_m, msg.yaw_rad);
  }
  publishStatus(rt, state);
}

void start(State& state) {
  const auto& p = state.options.process;
  if (p.start == "global") {
    state.localizer->startGlobalLocalization();
  } else if (p.start == "pose") {
    const auto& s = p.initial_sigma_xyyaw;
    if (!state.localizer->setInitialPose(p.initial_pose_xyyaw.pose(), Eigen::Vector3d(s[0] * s[0], s[1] * s[1], s[2] * s[2]).asDiagonal())) {
      spdlog::warn("localizer: configured {}; waiting for {}", state.localizer->status().last_problem,
                   p.initial_pose_channel);
    }
  }
}

void finish(const State& state) {
  const auto s = state.localizer->status();
  spdlog::info("localizer: {} {}, {} scans, {} updates, {} bad scans, {} rejected initial poses, {} recoveries, "
               "{} particles, score {:.3f}; beams: {} valid, {} no return, {} invalid; map sent {} times",
               state.localizer->algorithm(), stateName(state), s.num_scans, s.num_updates, s.num_bad_scans,
               s.num_rejected_initial_poses, s.num_recoveries, s.num_particles, s.score, state.beams_total.valid,
               state.beams_total.no_return, state.beams_total.invalid, state.num_map_sends);
}

}  // namespace

void attachLocalizer(bus::Runtime& rt, const LocalizerProcessOptions& options) {
  localization::MapLoadResult loaded = localization::loadMap(options.process.map_file);
  if (!loaded.map) throw options::Error(rt.flags().config_path + ": process.map_file: " + loaded.error);
  auto state = std::make_shared<State>(options);
  state->map_msg = bus::toGridMsg(0, *loaded.map);
  state->localizer = localization::makeLocalizer(options.localizer, std::move(*loaded.map));
  rt.every(1.0, [&rt, state] { publishStatus(rt, *state); });
  if (!rt.offline()) publishMap(rt, *state);
  rt.every(options.process.map_period_s, [&rt, state] { publishMap(rt, *state); });
  rt.onShutdown([&rt, state] {
    publishStatus(rt, *state);
    finish(*state);
  });
  start(*state);
  const auto& p = options.process;
  if (p.odometry_type == "wheel_odometry_t") {
    rt.bus().subscribe<cairn::wheel_odometry_t>(p.odometry_channel, [&rt, state](const cairn::wheel_odometry_t& msg) {
      onOdometry(rt, *state, msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad));
    });
  } else {
    rt.bus().subscribe<cairn::pose2_stamped_t>(p.odometry_channel, [&rt, state](const cairn::pose2_stamped_t& msg) {
      onOdometry(rt, *state, msg.utime, bus::fromMsg(msg));
    });
  }
  rt.bus().subscribe<cairn::laser_scan_t>(p.scan_channel,
                                          [&rt, state](const cairn::laser_scan_t& msg) { onScan(rt, *state, msg); });
  rt.bus().subscribe<cairn::pose2_stamped_t>(p.initial_pose_channel, [&rt, state](const cairn::pose2_stamped_t& msg) {
    onInitialPose(rt, *state, msg);
  });
}

}  // namespace cairn::localizer
