// cairn-feature-extractor: LIO-SAM-style preprocessing of every lidar sweep (libs/sensors
// scan_preprocessing.h): filters bad, occluded and grazing beams, de-skews the sweep with
// the wheel odometry poses and extracts corner and flat points.
//   cairn-feature-extractor --config configs/feature_extractor.yaml --offline IN.lcmlog -o OUT.lcmlog
// Subscribes LIDAR_SCAN and ODOM_WHEEL; publishes SCAN_FILTERED (laser_scan_t, laser frame,
// time offsets 0) and SCAN_FEATURES (scan_features_t, base frame).

#include <memory>

#include <spdlog/spdlog.h>

#include "bus/msg_conversion.h"
#include "bus/runtime.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/scan_features_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "sensors/scan_preprocessing.h"
#include "sensors/sweep_queue.h"

namespace cairn::feature_extractor {

struct ProcessOptions {
  std::string scan_channel = "LIDAR_SCAN";
  std::string odometry_channel = "ODOM_WHEEL";
  std::string filtered_channel = "SCAN_FILTERED";
  std::string features_channel = "SCAN_FEATURES";
  options::XyYaw lidar_mount_xyyaw{0.0, 0.0, 0.0};  // T_base_laser
  double odometry_wait_s = 0.5;  // a scan waits this long (in odometry time) for poses covering its sweep
  template <class V> void visit(V& v) {
    v("scan_channel", scan_channel);
    v("odometry_channel", odometry_channel);
    v("filtered_channel", filtered_channel);
    v("features_channel", features_channel);
    v("lidar_mount_xyyaw", lidar_mount_xyyaw);
    v("odometry_wait_s", odometry_wait_s, options::Range(0.0, 5.0));
  }
};

struct Options {
  ProcessOptions process;
  sensors::ScanPreprocessingOptions preprocessing;
  template <class V> void visit(V& v) {
    v("process", process);
    v("preprocessing", preprocessing);
  }
};

struct State {
  Options options;
  Pose2 T_base_laser;
  sensors::SweepQueue<cairn::laser_scan_t> pending{0.0};  // sweeps waiting for odometry, and the poses
  int64_t scans = 0, bad_scans = 0, no_pose = 0, deskewed = 0;
  int64_t invalid = 0, isolated = 0, occluded = 0, parallel = 0, corners = 0, flats = 0;
};

void processScan(bus::Runtime& rt, State& state, const cairn::laser_scan_t& msg) {
  LaserScan scan;
  if (!bus::fromMsg(msg, &scan)) {
    ++state.bad_scans;
    return;
  }
  sensors::PreprocessingCounts counts;
  const sensors::ScanFeatures features =
      sensors::preprocessScan(&scan, state.pending.poses(), state.T_base_laser, state.options.preprocessing, &counts);
  ++state.scans;
  state.invalid += counts.invalid;
  state.isolated += counts.isolated;
  state.occluded += counts.occluded;
  state.parallel += counts.parallel;
  if (counts.deskew == sensors::DeskewResult::kDone) ++state.deskewed;
  if (counts.deskew == sensors::DeskewResult::kNoPose) ++state.no_pose;
  state.corners += static_cast<int64_t>(features.corners.size());
  state.flats += static_cast<int64_t>(features.flats.size());

  rt.bus().publish(state.options.process.filtered_channel, bus::toMsg(scan, msg.frame_id));
  cairn::scan_features_t out;
  out.utime = msg.utime;
  out.frame_id = "base_link";
  out.num_corners = static_cast<int32_t>(features.corners.size());
  for (const auto& p : features.corners) {
    out.corner_x_m.push_back(static_cast<float>(p.p_base.x()));
    out.corner_y_m.push_back(static_cast<float>(p.p_base.y()));
    out.corner_curvature.push_back(p.curvature);
  }
  out.num_flats = static_cast<int32_t>(features.flats.size());
  for (const auto& p : features.flats) {
    out.flat_x_m.push_back(static_cast<float>(p.p_base.x()));
    out.flat_y_m.push_back(static_cast<float>(p.p_base.y()));
    out.flat_curvature.push_back(p.curvature);
  }
  rt.bus().publish(state.options.process.features_channel, out);
}

// Processes, in order, the waiting scans whose sweep the odometry covers, or that waited
// longer than odometry_wait_s (those are de-skewed by extrapolation, or passed on as they are).
void drain(bus::Runtime& rt, State& state, bool all) {
  state.pending.release(all, [&](const cairn::laser_scan_t& msg) { processScan(rt, state, msg); });
}

void attach(bus::Runtime& rt, const Options& options) {
  auto state = std::make_shared<State>();
  state->options = options;
  state->T_base_laser = options.process.lidar_mount_xyyaw.pose();
  state->pending = sensors::SweepQueue<cairn::laser_scan_t>(options.process.odometry_wait_s);
  rt.bus().subscribe<cairn::wheel_odometry_t>(options.process.odometry_channel,
                                              [&rt, state](const cairn::wheel_odometry_t& msg) {
                                                state->pending.poses().add(msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad));
                                                drain(rt, *state, false);
                                              });
  rt.bus().subscribe<cairn::laser_scan_t>(options.process.scan_channel, [&rt, state](const cairn::laser_scan_t& msg) {
    state->pending.push(msg);
    drain(rt, *state, false);
  });
  rt.onShutdown([&rt, state] {
    drain(rt, *state, true);
    spdlog::info("feature_extractor: {} scans ({} de-skewed, {} without odometry, {} undecodable); beams removed: "
                 "{} invalid, {} isolated, {} occluded, {} grazing; {} corners, {} flat points; {} odometry out of order",
                 state->scans, state->deskewed, state->no_pose, state->bad_scans, state->invalid, state->isolated, state->occluded,
                 state->parallel, state->corners, state->flats, state->pending.poses().rejected());
  });
}

}  // namespace cairn::feature_extractor

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "feature-extractor", "filters, de-skews and extracts corner and flat points from every lidar sweep",
    {"LIDAR_SCAN", "ODOM_WHEEL"},
    {"SCAN_FILTERED", "SCAN_FEATURES"}};

int main(int argc, char** argv) {
  return cairn::bus::runProcess(argc, argv, kInfo, [](cairn::bus::Runtime& rt) {
    cairn::feature_extractor::attach(rt, rt.loadOptions<cairn::feature_extractor::Options>());
  });
}
