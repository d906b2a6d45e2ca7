#include "mapper_node.h"

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include <spdlog/spdlog.h>

#include "bus/admit_odometry.h"
#include "bus/grid_conversion.h"
#include "bus/msg_conversion.h"
#include "core/angles.h"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/trajectory_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/odometry_estimate_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "io/map_server.h"
#include "lidar_mount.h"
#include "io/tum.h"
#include "mapping/map_state.h"
#include "mapping/scan_collator.h"
#include "scan_conversion.h"
#include "sensors/scan_preprocessing.h"
#include "sensors/sweep_queue.h"

namespace cairn::mapper {
namespace {

// De-skew counts: sweeps moved to their stamp, sweeps without odometry covering them (passed
// on as recorded), sweeps without per-beam time offsets (nothing to do) and undecodable ones.
struct DeskewCounts {
  long deskewed = 0, no_odometry = 0, untimed = 0, undecodable = 0;
};

struct State {
  State(const ProcessOptions& p, std::string name)
      : process(p),
        mount(p.declaredMount(), p.tf_static_channel),
        algorithm(std::move(name)),
        collator(p.odometry_wait_s),
        sweeps(p.odometry_wait_s) {}
  ProcessOptions process;
  LidarMount mount;  // the config's, or (config empty) TF_STATIC's: lidar_mount.h
  std::unique_ptr<mapping::Mapper> slam;  // slam::makeMapper's: graph SLAM or the particle filter
  std::string algorithm;                  // SLAM_STATUS
  Utime resume_after_utime = 0;           // with a loaded state: its last scan
  long num_skipped_before_state = 0;
  mapping::ScanCollator collator;
  OdometryGate odometry_gate;
  // The motion prior as it arrives (odometry_channel): poses admitted, and the bus time of the last.
  long num_priors = 0;
  Utime last_prior_received = 0;
  std::optional<ImuYawPrior> imu_yaw_prior;  // process.imu_yaw_prior enabled: the rotation from the gyro
  // With deskew: the sweeps (with beam timing) waiting for odometry covering their last beam
  // before they go to the collator, and the odometry poses.
  sensors::SweepQueue<cairn::laser_scan_t> sweeps;
  DeskewCounts deskew_counts;
  std::vector<Utime> scan_utimes;
  std::vector<double> latencies_s;
  ConversionCounts beams;
  Utime last_scan_utime = 0;
  // The last map rendered, and what it was rendered from: the map changes only when a scan
  // is inserted (new node) or an optimisation moves the submaps.
  std::optional<mapping::OccupancyGrid> map;
  std::pair<int, int> map_nodes_optimizations{-1, -1};
  long num_map_renders = 0;
  int num_submaps_trimmed = 0;  // at the last status
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<size_t>(p * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// The map, rendered again only if it changed since the last render.
const mapping::OccupancyGrid& currentMap(State& state) {
  const mapping::MapperStatus s = state.slam->status();
  const std::pair<int, int> version{s.num_nodes, s.num_optimizations};
  if (!state.map || version != state.map_nodes_optimizations) {
    state.map = state.slam->occupancyGrid();
    state.map_nodes_optimizations = version;
    ++state.num_map_renders;
  }
  return *state.map;
}

// MAP when it changed; live, also the unchanged map again (no redraw) for late subscribers.
// Offline the log gets each distinct map once. `always`: publish even if unchanged (the end).
void publishMap(bus::Runtime& rt, State& state, bool always = false) {
  const long renders = state.num_map_renders;
  const mapping::OccupancyGrid& grid = currentMap(state);
  const bool changed = state.num_map_renders != renders;
  if (grid.width > 0 && (changed || always || !rt.offline())) rt.bus().publish("MAP", bus::toGridMsg(rt.now(), grid));
}

void publishTrajectory(bus::Runtime& rt, State& state) {
  cairn::trajectory_t msg;
  msg.utime = rt.now();
  msg.frame_id = "map";
  for (const auto& point : state.slam->trajectory()) {
    msg.pose_utimes.push_back(point.utime);
    msg.poses.push_back(bus::toMsg(point.T_map_base));
  }
  msg.num_poses = static_cast<int32_t>(msg.poses.size());
  rt.bus().publish("TRAJECTORY", msg);
}

// Where the motion prior comes from and whether it flows, for the status line: "prior
// ODOM_ESTIMATE: 1200 poses, 310/312 scans" (graph SLAM: scans predicted with it / all), and ", silent 3.0 s"
// once nothing arrived for longer than a scan waits for it (scans are then placed by constant
// velocity and scan matching alone until it is back).
std::string priorState(const bus::Runtime& rt, const State& state, const mapping::MapperStatus& s) {
  const ProcessOptions& p = state.process;
  std::string text = "prior " + p.odometry_channel + ": " + std::to_string(state.num_priors) + " poses";
  // (the particle filter holds the last odometry for a scan without it and does not count those)
  if (!s.particle_filter) {
    text += ", " + std::to_string(s.num_scans - s.num_scans_without_odometry) + "/" + std::to_string(s.num_scans) + " scans";
  }
  if (const auto& imu = state.imu_yaw_prior) {
    text += ", rotation from " + p.imu_yaw_prior.channel + " in " + std::to_string(imu->stepsFromGyro()) + "/" +
            std::to_string(imu->stepsFromGyro() + imu->stepsFromOdometry()) + " steps";
  }
  const double silent_s = utimeToSeconds(rt.now() - state.last_prior_received);
  if (state.num_priors > 0 && silent_s > p.odometry_wait_s) {
    char silent[32];
    std::snprintf(silent, sizeof silent, ", silent %.1f s", silent_s);
    text += silent;
  }
  return text;
}

void publishStatus(bus::Runtime& rt, State& state) {
  const mapping::MapperStatus s = state.slam->status();
  cairn::slam_status_t msg;
  msg.utime = rt.now();
  msg.algorithm = state.algorithm;
  msg.num_scans = s.num_scans;
  msg.num_dropped_scans = s.num_dropped_scans;
  msg.num_nodes = s.num_nodes;
  msg.num_submaps = s.num_submaps;
  msg.num_constraints = s.num_constraints;
  msg.num_loop_closures = s.num_loop_closures;
  msg.num_optimizations = s.num_optimizations;
  // Wall-clock figures would make offline output differ run to run: live only.
  const bool live = !rt.offline();
  msg.last_optimization_s = live ? s.last_optimization_s : 0.0;
  msg.local_slam_latency_median_s = live ? percentile(state.latencies_s, 0.5) : 0.0;
  msg.local_slam_latency_p99_s = live ? percentile(state.latencies_s, 0.99) : 0.0;
  msg.num_particles = 0;
  msg.effective_sample_size = 0.0;
  msg.num_resamples = 0;
  if (const auto& r = s.particle_filter) {
    msg.num_particles = r->num_particles;
    msg.effective_sample_size = r->effective_sample_size;
    msg.num_resamples = r->num_resamples;
    rt.setState("particles " + std::to_string(r->num_particles) + ", N_eff " + std::to_string(r->effective_sample_size) +
                ", steps " + std::to_string(r->num_steps) + ", resamples " + std::to_string(r->num_resamples) + "; " +
                priorState(rt, state, s));
  } else {
    rt.setState("nodes " + std::to_string(s.num_nodes) + ", submaps " + std::to_string(s.num_submaps) +
                ", loop closures " + std::to_string(s.num_loop_closures) + "; " + priorState(rt, state, s));
  }
  rt.bus().publish("SLAM_STATUS", msg);
#ifdef __GLIBC__
  // Submaps the trimmer took out leave free pages inside the heap: hand them back.
  if (s.num_submaps_trimmed != state.num_submaps_trimmed) malloc_trim(0);
#endif
  state.num_submaps_trimmed = s.num_submaps_trimmed;
}

void process(bus::Runtime& rt, State& state, const std::vector<mapping::TimedScan>& scans) {
  for (const mapping::TimedScan& scan : scans) {
    const auto start = std::chrono::steady_clock::now();
    const mapping::ScanResult result = state.slam->addScan(scan.utime, scan.scan_base);
    state.latencies_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    state.scan_utimes.push_back(scan.utime);
    rt.bus().publish("POSE_MAP", bus::toStampedMsg(scan.utime, "map", "base_link", result.T_map_base));
  }
}

bool hasBeamTiming(const cairn::laser_scan_t& msg) {
  return std::any_of(msg.time_offset_s.begin(), msg.time_offset_s.end(), [](float t) { return t != 0.0f; });
}

void collate(bus::Runtime& rt, State& state, const cairn::laser_scan_t& msg) {
  process(rt, state, state.collator.addScan(msg.utime, toRangeData(msg, *state.mount.mount(), &state.beams)));
}

// The sweep moved to the laser pose at its stamp with the buffered odometry (or passed on
// as recorded when the odometry does not cover it), then on to the collator.
void deskewAndCollate(bus::Runtime& rt, State& state, const cairn::laser_scan_t& msg) {
  LaserScan scan;
  if (!bus::fromMsg(msg, &scan)) {
    ++state.deskew_counts.undecodable;  // sizes disagree: toRangeData uses what it can
    collate(rt, state, msg);
    return;
  }
  const sensors::DeskewResult result =
      sensors::deskewScan(&scan, state.sweeps.poses(), *state.mount.mount(), state.process.deskew);
  if (result == sensors::DeskewResult::kDone) {
    ++state.deskew_counts.deskewed;
  } else {
    ++state.deskew_counts.no_odometry;
  }
  collate(rt, state, result == sensors::DeskewResult::kDone ? bus::toMsg(scan, msg.frame_id) : msg);
}

// Releases, in order, the waiting sweeps whose last beam the odometry covers, or that waited
// more than odometry_wait_s of scan time (de-skewed by extrapolation, or passed on as recorded).
void drainSweeps(bus::Runtime& rt, State& state, bool all) {
  state.sweeps.release(all, [&](const cairn::laser_scan_t& msg) { deskewAndCollate(rt, state, msg); });
}

void onScan(bus::Runtime& rt, State& state, const cairn::laser_scan_t& msg) {
  if (!state.mount.forScan(rt.bus(), state.process.scan_channel, msg.frame_id)) return;  // dropped and counted
  if (msg.utime <= state.resume_after_utime) {
    ++state.num_skipped_before_state;  // already in the loaded state
    return;
  }
  if (msg.utime <= state.last_scan_utime) {
    rt.bus().countDropped(state.process.scan_channel, "scan stamp not after the previous one");
    return;
  }
  state.last_scan_utime = msg.utime;
  if (state.process.deskew.enabled && (hasBeamTiming(msg) || !state.sweeps.empty())) {
    state.sweeps.push(msg);
    drainSweeps(rt, state, false);
    return;
  }
  // Without beam timing there is nothing to de-skew: straight to the collator, as with
  // deskew off (so results on such logs do not depend on the option).
  if (state.process.deskew.enabled) ++state.deskew_counts.untimed;
  collate(rt, state, msg);
}

void writeMap(const mapping::OccupancyGrid& grid, const std::string& path) {
  io::writeMapServer(path, grid);
  spdlog::info("mapper: wrote a {}x{} map to {}", grid.width, grid.height, path);
}

void saveState(const mapping::MapState& saved, const std::string& path, const char* what = "the state") {
  const auto start = std::chrono::steady_clock::now();
  mapping::saveMapState(path, saved);
  spdlog::info("mapper: saved {} ({} nodes, {} submaps, {} constraints, {:.1f} MB) to {} in {:.2f} s",
               what, saved.pose_graph.nodes.size(), saved.pose_graph.submaps.size(), saved.pose_graph.constraints.size(),
               static_cast<double>(std::filesystem::file_size(path)) / 1e6, path,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// One line per constraint, for checking loop closures against ground truth (bench/mapping_sim).
void writeConstraints(const mapping::MapState& saved, const std::string& path) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (out == nullptr) throw std::runtime_error(path + ": cannot open for writing");
  std::fprintf(out,
               "# cairn-mapper constraints: kind submap node node_utime x_m y_m yaw_rad score residual_m residual_deg\n"
               "# kind: loop (an accepted loop closure) or local (local SLAM inserted the node into the submap).\n"
               "# x_m y_m yaw_rad: T_submap_node, the node's base pose in the submap frame (local SLAM's frame\n"
               "# moved to the sensor position of the submap's first node). score: mean probability of the\n"
               "# node's loop-closure points in the submap's grid at that pose. residual: how far the optimised\n"
               "# graph (T_global_submap^-1 T_global_node) is from the constraint, translation and |yaw|.\n"
               "# Loop closures dropped (optimised residual over pose_graph.max_loop_closure_residual_m) are not\n"
               "# listed: %d dropped.\n",
               saved.pose_graph.num_loop_closures_dropped);
  int num_loop_closures = 0;
  for (const mapping::ConstraintRecord& c : mapping::constraintRecords(saved)) {
    const Pose2 residual = c.T_submap_node.between(c.T_submap_node_optimized);
    std::fprintf(out, "%s %d %d %lld %.9f %.9f %.9f %.6f %.6f %.4f\n", c.loop_closure ? "loop" : "local", c.submap,
                 c.node, static_cast<long long>(c.node_utime), c.T_submap_node.x(), c.T_submap_node.y(),
                 c.T_submap_node.yaw(), c.score, residual.translation().norm(), radToDeg(std::abs(residual.yaw())));
    num_loop_closures += c.loop_closure ? 1 : 0;
  }
  const bool ok = std::fflush(out) == 0 && !std::ferror(out);
  std::fclose(out);
  if (!ok) throw std::runtime_error(path + ": write failed");
  spdlog::info("mapper: wrote {} constraints ({} loop closures) to {}; {} loop closures dropped",
               saved.pose_graph.constraints.size(), num_loop_closures, path, saved.pose_graph.num_loop_closures_dropped);
}

void finish(bus::Runtime& rt, State& state, const Outputs& outputs) {
  drainSweeps(rt, state, true);
  process(rt, state, state.collator.flush());
  // A loaded state was optimised before it was saved: with no new scan, optimising it again
  // would only move it by solver noise.
  if (state.resume_after_utime == 0 || !state.latencies_s.empty()) state.slam->finish();
  publishMap(rt, state, true);
  publishTrajectory(rt, state);
  publishStatus(rt, state);
  if (!outputs.map_yaml.empty()) writeMap(currentMap(state), outputs.map_yaml);
  if (!outputs.state.empty() || !outputs.constraints.empty()) {
    const mapping::MapState saved = state.slam->captureState();
    if (!outputs.state.empty()) saveState(saved, outputs.state);
    if (!outputs.constraints.empty()) writeConstraints(saved, outputs.constraints);
  }
  if (state.num_skipped_before_state > 0) {
    spdlog::info("mapper: skipped {} scans already in the loaded state", state.num_skipped_before_state);
  }
  if (!outputs.trajectory_tum.empty()) {
    io::Trajectory trajectory;
    const Pose2 mount = state.mount.mount().value_or(Pose2());  // none: no scan was mapped
    for (Utime utime : state.scan_utimes) {
      if (auto pose = state.slam->poseAt(utime)) {
        trajectory.push_back({utime, outputs.trajectory_frame == "lidar" ? *pose * mount : *pose});
      }
    }
    io::writeTum(outputs.trajectory_tum, trajectory);
    spdlog::info("mapper: wrote {} {} poses to {}", trajectory.size(), outputs.trajectory_frame, outputs.trajectory_tum);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const mapping::MapperStatus s = state.slam->status();
  spdlog::info("mapper: {} scans, {} nodes, {} submaps, {} loop closures; local SLAM per scan median {:.2f} ms, "
               "p99 {:.2f} ms; peak RSS {:.0f} MB; beams: {} returns, {} misses, {} invalid; scans: {} out of order, "
               "{} without odometry, {} placed from an extra guess ({} indistinct guesses not taken); map rendered {} "
               "times; {} loop closures dropped by the optimised graph; {} nodes without a trusted scan-to-scan match; "
               "loop closure grids built {} times, {:.0f} MB held",
               s.num_scans, s.num_nodes, s.num_submaps, s.num_loop_closures, 1e3 * percentile(state.latencies_s, 0.5),
               1e3 * percentile(state.latencies_s, 0.99), usage.ru_maxrss / 1024.0, state.beams.returns,
               state.beams.misses, state.beams.invalid, s.num_dropped_scans, s.num_scans_without_odometry,
               s.num_extra_predictions_taken, s.num_extra_predictions_indistinct, state.num_map_renders,
               s.num_loop_closures_dropped, s.num_scan_to_scan_rejected, s.num_loop_closure_grids_built,
               s.loop_closure_grids_mb);
  if (s.num_submaps_trimmed > 0) {
    spdlog::info("mapper: overlapping-submaps trimmer: {} submaps and {} nodes trimmed (of {} and {})", s.num_submaps_trimmed,
                 s.num_nodes_trimmed, s.num_submaps, s.num_nodes);
  }
  if (const auto& imu = state.imu_yaw_prior) {
    spdlog::info("mapper: IMU yaw-rate prior: {} odometry steps turned by the gyro, {} by the odometry (gyro not covering them)",
                 imu->stepsFromGyro(), imu->stepsFromOdometry());
  }
  if (state.process.deskew.enabled) {
    const DeskewCounts& d = state.deskew_counts;
    spdlog::info("mapper: de-skew: {} sweeps de-skewed, {} without odometry covering them (as recorded), {} without "
                 "beam timing (as recorded), {} undecodable; {} odometry out of order",
                 d.deskewed, d.no_odometry, d.untimed, d.undecodable, state.sweeps.poses().rejected());
  }
  // Offline, a log that never gave a mount mapped nothing: a failed run, not an empty map.
  if (!state.mount.reportAtEnd(state.process.scan_channel) && rt.offline()) rt.requestStop(1);
}

void attach(bus::Runtime& rt, const std::shared_ptr<State>& state, const Outputs& outputs) {
  // The motion prior, from the wheels or from fusion: the same handling once it is a pose.
  const auto on_odometry = [&rt, state](Utime utime, const Pose2& odometry) {
    if (!bus::admitOdometry(rt.bus(), state->odometry_gate, state->process.odometry_channel, utime, odometry)) return;
    ++state->num_priors;
    state->last_prior_received = rt.now();
    const Pose2 pose = state->imu_yaw_prior ? state->imu_yaw_prior->apply(utime, odometry) : odometry;
    state->slam->addOdometry(utime, pose);
    if (state->process.deskew.enabled) {
      state->sweeps.poses().add(utime, pose);
      drainSweeps(rt, *state, false);
    }
    process(rt, *state, state->collator.addOdometry(utime));
  };
  const std::string& type = state->process.odometry_type;
  const std::string& channel = state->process.odometry_channel;
  if (type == "odometry_estimate_t") {
    rt.bus().subscribe<cairn::odometry_estimate_t>(
        channel, [on_odometry](const cairn::odometry_estimate_t& msg) { on_odometry(msg.utime, {msg.x_m, msg.y_m, msg.yaw_rad}); });
  } else if (type == "pose2_stamped_t") {
    rt.bus().subscribe<cairn::pose2_stamped_t>(
        channel, [on_odometry](const cairn::pose2_stamped_t& msg) { on_odometry(msg.utime, bus::fromMsg(msg)); });
  } else {
    rt.bus().subscribe<cairn::wheel_odometry_t>(
        channel, [on_odometry](const cairn::wheel_odometry_t& msg) { on_odometry(msg.utime, {msg.x_m, msg.y_m, msg.yaw_rad}); });
  }
  if (state->process.imu_yaw_prior.enabled) {
    state->imu_yaw_prior.emplace(state->process.imu_yaw_prior);
    rt.bus().subscribe<cairn::imu_t>(state->process.imu_yaw_prior.channel, [&rt, state](const cairn::imu_t& msg) {
      if (!state->imu_yaw_prior->addRate(msg.utime, msg.angular_velocity_radps[2])) {
        rt.bus().countDropped(state->process.imu_yaw_prior.channel, "yaw rate not finite or stamp not after the previous one");
      }
    });
  }
  state->mount.subscribe(rt.bus());
  rt.bus().subscribe<cairn::laser_scan_t>(state->process.scan_channel,
                                          [&rt, state](const cairn::laser_scan_t& msg) { onScan(rt, *state, msg); });
  // Offline, the map and trajectory (which grow with the map) at a bounded rate in log time.
  const ProcessOptions& p = state->process;
  const double offline_period_s = p.offline_output_period_s;
  rt.every(rt.offline() ? std::max(p.map_period_s, offline_period_s) : p.map_period_s,
           [&rt, state] { publishMap(rt, *state); });
  rt.every(rt.offline() ? std::max(p.trajectory_period_s, offline_period_s) : p.trajectory_period_s,
           [&rt, state] { publishTrajectory(rt, *state); });
  rt.every(1.0, [&rt, state] { publishStatus(rt, *state); });
  if (outputs.checkpoint_every_s > 0) {
    // A checkpoint is the state as it stands (no final optimisation): a mapper restarted on
    // it continues as from any saved state. A failed write is logged and retried next time.
    rt.every(outputs.checkpoint_every_s, [state, path = outputs.state] {
      try {
        saveState(state->slam->captureState(), path, "a checkpoint");
      } catch (const mapping::MapStateError& e) {
        spdlog::error("mapper: checkpoint not written: {}", e.what());
      }
    });
  }
  rt.onShutdown([&rt, state, outputs] { finish(rt, *state, outputs); });
}

// The mapper continuing from a saved state, with the state's SLAM options.
std::unique_ptr<mapping::Mapper> loadMapper(const std::string& path, slam::MapperOptions options, State* state) {
  const auto start = std::chrono::steady_clock::now();
  mapping::MapState saved;
  try {
    saved = mapping::loadMapState(path);
  } catch (const mapping::MapStateError& e) {
    throw options::Error(std::string("--load-state: ") + e.what());  // exit code 2, for procman's on_failure
  }
  mapping::GraphSlamOptions slam_options = saved.options;
  slam_options.pose_graph.run_in_background = options.graph_slam.pose_graph.run_in_background;
  if (options::toYaml(slam_options) != options::toYaml(options.graph_slam)) {
    spdlog::warn("mapper: {} was mapped with SLAM options other than the config's; continuing with the state's", path);
  }
  options.graph_slam = slam_options;
  auto slam = slam::makeMapper(options, saved);
  for (const mapping::ScanData& scan : saved.scans) state->scan_utimes.push_back(scan.utime);
  if (!saved.scans.empty()) state->resume_after_utime = saved.scans.back().utime;
  spdlog::info("mapper: continuing from {} ({} nodes, {} submaps, scans up to utime {}), loaded in {:.2f} s", path,
               saved.pose_graph.nodes.size(), saved.pose_graph.submaps.size(), state->resume_after_utime,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return slam;
}

// True when `load_state` names the file --save-state writes (the resume-after-restart setup).
bool isSaveState(const std::string& load_state, const Outputs& outputs) {
  if (outputs.state.empty()) return false;
  std::error_code error;
  const auto a = std::filesystem::weakly_canonical(load_state, error);
  const auto b = std::filesystem::weakly_canonical(outputs.state, error);
  return !error && a == b;
}

}  // namespace

void attachMapper(bus::Runtime& rt, MapperProcessOptions options, const Outputs& outputs, const std::string& load_state) {
  slam::MapperOptions& slam = options.slam;
  if (rt.offline() && !options.process.background_when_offline) slam.graph_slam.pose_graph.run_in_background = false;
  if (outputs.checkpoint_every_s > 0 && outputs.state.empty()) {
    throw options::Error("--checkpoint-every needs --save-state, the file the checkpoints go to");
  }
  auto state = std::make_shared<State>(options.process, slam.algorithm);
  std::error_code error;
  const bool resume = !load_state.empty() && (std::filesystem::exists(load_state, error) || !isSaveState(load_state, outputs));
  if (!load_state.empty() && !resume) {
    spdlog::info("mapper: {} does not exist yet: mapping from scratch (--save-state writes it)", load_state);
  }
  state->slam = resume ? loadMapper(load_state, slam, state.get()) : slam::makeMapper(slam);
  if (!state->slam->savesState()) {
    const std::string keeps_none = ": algorithm " + slam.algorithm + " keeps no state (graph_slam does)";
    if (!outputs.state.empty()) throw options::Error("--save-state" + keeps_none);
    if (!outputs.constraints.empty()) throw options::Error("--constraints-out" + keeps_none);
  }
  attach(rt, state, outputs);
}

}  // namespace cairn::mapper
