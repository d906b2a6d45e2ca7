// cairn-bench-rbpf: one cell of the particle-filter study. Runs the RBPF offline over an
// LCM log (odometry and scans as cairn-mapper receives them, through the same scan
// collator and scan conversion), writes the best particle's pose at every scan stamp
// (TUM) and the filter's statistics (JSON):
//
//   cairn-bench-rbpf --config configs/mapper/rbpf.yaml --offline intel.lcmlog -o /tmp/out.lcmlog
//     --trajectory-out traj.tum [--trajectory-frame lidar] --stats-out stats.json [--particles 30] [--minimum-score 0]
//     [--seed 1] [--steps-out steps.csv]
//
// --steps-out writes one line per filter step, for finding where and how a run goes wrong:
// N_eff before resampling, whether it resampled, the best particle, whether the best
// particle's path is a continuation of the previous best's (and if not, how many steps back
// the two paths meet), the distinct ancestors the particles have 10 and 50 steps back, and
// the spread of the particle poses.

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <unordered_set>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "bus/msg_conversion.h"
#include "bus/runtime.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "io/tum.h"
#include "lidar_mount.h"
#include "mapping/scan_collator.h"
#include "rbpf_config.h"
#include "scan_conversion.h"

namespace {

using namespace cairn;

struct State {
  explicit State(const bench::RbpfMapperConfig& c)
      : config(c),
        mount(c.process.declaredMount(), c.process.tf_static_channel),
        mapper(c.slam.rbpf),
        collator(c.process.odometry_wait_s) {}
  bench::RbpfMapperConfig config;
  mapper::LidarMount mount;  // process.lidar_mount_xyyaw, or TF_STATIC's as cairn-mapper takes it
  particle_slam::RbpfMapper mapper;
  mapping::ScanCollator collator;
  mapper::ConversionCounts beams;
  std::vector<Utime> scan_utimes;
  Utime last_scan_utime = 0;
  double step_seconds = 0.0;  // wall time in scans that ran a filter step
  int steps = 0;
  double neff_sum = 0.0;
  double neff_min = 1e300;
  std::ofstream steps_out;
  int last_resamples = 0;
  std::shared_ptr<particle_slam::TrajectoryNode> last_best;  // held: its path may die out in resampling
  int best_switches = 0;  // steps whose best particle does not continue the previous best's path
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// Distinct nodes the particles' paths pass through `depth` steps back.
int distinctAncestors(const std::vector<particle_slam::Particle>& particles, int depth) {
  std::unordered_set<const particle_slam::TrajectoryNode*> nodes;
  for (const particle_slam::Particle& p : particles) {
    const particle_slam::TrajectoryNode* node = p.node.get();
    for (int d = 0; d < depth && node->parent; ++d) node = node->parent.get();
    nodes.insert(node);
  }
  return static_cast<int>(nodes.size());
}

// Steps back from `a` to the node its path shares with `b`'s.
int stepsToCommonAncestor(const particle_slam::TrajectoryNode* a, const particle_slam::TrajectoryNode* b) {
  std::unordered_set<const particle_slam::TrajectoryNode*> on_b;
  for (; b != nullptr; b = b->parent.get()) on_b.insert(b);
  int steps = 0;
  for (; a != nullptr && on_b.count(a) == 0; a = a->parent.get()) ++steps;
  return steps;
}

void traceStep(State& state, Utime utime, const mapping::ScanResult& result) {
  const particle_slam::ParticleFilter& filter = state.mapper.filter();
  const auto& particles = filter.particles();
  const particle_slam::RbpfStatus s = state.mapper.rbpfStatus();
  const int best = filter.bestIndex();
  const particle_slam::TrajectoryNode* best_node = particles[static_cast<size_t>(best)].node.get();
  // After a resampling the copies have new nodes on the same parents: compare the parents.
  const bool continues = state.last_best == nullptr || best_node->parent == state.last_best;
  const int back = continues ? 0 : stepsToCommonAncestor(best_node->parent.get(), state.last_best.get());
  if (!continues) ++state.best_switches;
  double mx = 0.0, my = 0.0;
  for (const auto& p : particles) {
    mx += p.pose.x() / static_cast<double>(particles.size());
    my += p.pose.y() / static_cast<double>(particles.size());
  }
  double var = 0.0, yaw_var = 0.0;
  const double best_yaw = particles[static_cast<size_t>(best)].pose.yaw();
  for (const auto& p : particles) {
    var += ((p.pose.x() - mx) * (p.pose.x() - mx) + (p.pose.y() - my) * (p.pose.y() - my)) /
           static_cast<double>(particles.size());
    const double dyaw = std::remainder(p.pose.yaw() - best_yaw, 2.0 * M_PI);
    yaw_var += dyaw * dyaw / static_cast<double>(particles.size());
  }
  const auto& pose = particles[static_cast<size_t>(best)].pose;
  state.steps_out << utimeToSeconds(utime) << "," << s.num_steps - 1 << "," << s.effective_sample_size << ","
                  << (s.num_resamples > state.last_resamples ? 1 : 0) << "," << best << "," << (continues ? 1 : 0)
                  << "," << back << "," << distinctAncestors(particles, 10) << "," << distinctAncestors(particles, 50)
                  << "," << std::sqrt(var) << "," << std::sqrt(yaw_var) << "," << result.match_score << ","
                  << s.num_fallbacks << "," << s.num_reversed_odometry << "," << pose.x() << "," << pose.y() << ","
                  << pose.yaw() << "\n";
  state.last_resamples = s.num_resamples;
  state.last_best = particles[static_cast<size_t>(best)].node;
}

void process(bus::Runtime& rt, State& state, const std::vector<mapping::TimedScan>& scans) {
  for (const mapping::TimedScan& scan : scans) {
    const auto t0 = std::chrono::steady_clock::now();
    const mapping::ScanResult result = state.mapper.addScan(scan.utime, scan.scan_base);
    if (result.status == mapping::ScanStatus::kInserted) {
      state.step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++state.steps;
      const double neff = state.mapper.rbpfStatus().effective_sample_size;
      if (state.steps > 1) {
        state.neff_sum += neff;
        state.neff_min = std::min(state.neff_min, neff);
      }
      if (state.steps_out.is_open()) traceStep(state, scan.utime, result);
    }
    state.scan_utimes.push_back(scan.utime);
    rt.bus().publish("POSE_MAP", bus::toStampedMsg(scan.utime, "map", "base_link", result.T_map_base));
  }
}

void finish(bus::Runtime& rt, State& state, const std::string& trajectory_out, const std::string& trajectory_frame,
            const std::string& stats_out) {
  for (const auto& scan : state.collator.flush()) {
    state.mapper.addScan(scan.utime, scan.scan_base);
    state.scan_utimes.push_back(scan.utime);
  }
  state.mapper.finish();  // as cairn-mapper does before it writes the trajectory
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - state.start).count();
  io::Trajectory trajectory;
  const Pose2 mount = state.mount.mount().value_or(Pose2());  // none: no scan was mapped
  for (Utime utime : state.scan_utimes) {
    if (auto pose = state.mapper.poseAt(utime)) {
      trajectory.push_back({utime, trajectory_frame == "lidar" ? *pose * mount : *pose});
    }
  }
  if (!trajectory_out.empty()) io::writeTum(trajectory_out, trajectory);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const particle_slam::RbpfStatus s = state.mapper.rbpfStatus(true);
  const double log_s = trajectory.empty() ? 0.0 : utimeToSeconds(trajectory.back().utime - trajectory.front().utime);
  nlohmann::json json = {
      {"particles", s.num_particles},
      {"minimum_score", state.config.slam.rbpf.filter.minimum_score},
      {"scans", static_cast<int>(state.scan_utimes.size())},
      {"steps", s.num_steps},
      {"resamples", s.num_resamples},
      {"proposal_draws", s.num_matched},
      {"fallback_draws", s.num_fallbacks},
      {"tracked_start_draws", s.num_tracked},
      {"matched_between_steps", s.num_matched_between_steps},
      {"line_refined_between_steps", s.num_line_refined_between_steps},
      {"line_refined_draws", s.num_line_refined_draws},
      {"reversed_odometry", s.num_reversed_odometry},
      {"constant_velocity", s.num_constant_velocity},
      {"neff_last", s.effective_sample_size},
      {"neff_mean", state.steps > 1 ? state.neff_sum / (state.steps - 1) : 0.0},
      {"neff_min", state.steps > 1 ? state.neff_min : 0.0},
      {"best_switches", state.best_switches},
      {"map_tiles", s.num_tiles},
      {"map_tiles_mb", s.map_memory_mb},
      {"filter_seconds", state.step_seconds},
      {"ms_per_step", state.steps > 0 ? 1e3 * state.step_seconds / state.steps : 0.0},
      {"process_wall_s", wall_s},
      {"log_seconds", log_s},
      {"peak_rss_mb", static_cast<double>(usage.ru_maxrss) / 1024.0},
      {"beams", {{"returns", state.beams.returns}, {"misses", state.beams.misses}, {"invalid", state.beams.invalid}}}};
  if (!stats_out.empty()) std::ofstream(stats_out) << json.dump(2) << "\n";
  spdlog::info("rbpf: {} particles, {} scans, {} steps, {} resamples, N_eff last {:.1f}, {:.1f} ms per step, "
               "{} map tiles ({:.0f} MB), peak RSS {:.0f} MB",
               s.num_particles, state.scan_utimes.size(), s.num_steps, s.num_resamples, s.effective_sample_size,
               state.steps > 0 ? 1e3 * state.step_seconds / state.steps : 0.0, s.num_tiles, s.map_memory_mb,
               static_cast<double>(usage.ru_maxrss) / 1024.0);
  if (!state.mount.reportAtEnd(state.config.process.scan_channel)) rt.requestStop(1);  // mapped nothing
}

// What --help says.
const bus::ProcessInfo kInfo{"bench-rbpf", "the particle filter over a log, with per-step statistics for the bench",
                             {"LIDAR_SCAN", "ODOM_WHEEL", "TF_STATIC"}, {}};

}  // namespace

int main(int argc, char** argv) {
  std::string trajectory_out, trajectory_frame = "base", stats_out, steps_out;
  int particles = 0;
  int seed = -1;
  double minimum_score = -1.0;
  return bus::runProcess(
      argc, argv, kInfo,
      [&](bus::Runtime& rt) {
        auto config = rt.loadOptions<bench::RbpfMapperConfig>();
        if (config.slam.algorithm != "rbpf") {
          throw options::Error(rt.flags().config_path + ": cairn-bench-rbpf runs the particle filter (algorithm: rbpf)");
        }
        if (particles > 0) config.slam.rbpf.filter.num_particles = particles;
        if (minimum_score >= 0.0) config.slam.rbpf.filter.minimum_score = minimum_score;
        if (seed >= 0) config.slam.rbpf.filter.seed = seed;
        auto state = std::make_shared<State>(config);
        if (!steps_out.empty()) {
          state->steps_out.open(steps_out);
          state->steps_out.precision(10);
          state->steps_out << "t_s,step,neff,resampled,best,best_continues,best_switch_back_steps,ancestors_10,"
                              "ancestors_50,spread_m,spread_yaw_rad,best_score,fallbacks,reversed,x_m,y_m,yaw_rad\n";
        }
        rt.bus().subscribe<cairn::wheel_odometry_t>(
            config.process.odometry_channel, [&rt, state](const cairn::wheel_odometry_t& msg) {
              state->mapper.addOdometry(msg.utime, Pose2(msg.x_m, msg.y_m, msg.yaw_rad));
              process(rt, *state, state->collator.addOdometry(msg.utime));
            });
        rt.bus().subscribe<cairn::laser_scan_t>(config.process.scan_channel, [&rt, state](const cairn::laser_scan_t& msg) {
          if (msg.utime <= state->last_scan_utime) {
            rt.bus().countDropped(state->config.process.scan_channel, "scan stamp not after the previous one");
            return;
          }
          const Pose2* mount = state->mount.forScan(rt.bus(), state->config.process.scan_channel, msg.frame_id);
          if (mount == nullptr) return;  // dropped and counted
          state->last_scan_utime = msg.utime;
          process(rt, *state, state->collator.addScan(msg.utime, mapper::toRangeData(msg, *mount, &state->beams)));
        });
        state->mount.subscribe(rt.bus());
        rt.onShutdown([&rt, state, &trajectory_out, &trajectory_frame, &stats_out] {
          finish(rt, *state, trajectory_out, trajectory_frame, stats_out);
        });
      },
      [&](CLI::App& app) {
        app.add_option("--trajectory-out", trajectory_out, "at the end, the best particle's pose at every scan (TUM)");
        app.add_option("--trajectory-frame", trajectory_frame,
                       "pose of base_link or of the lidar (base_link with process.lidar_mount_xyyaw) in --trajectory-out")
            ->check(CLI::IsMember({"base", "lidar"}));
        app.add_option("--stats-out", stats_out, "at the end, the filter's statistics (JSON)");
        app.add_option("--particles", particles, "overrides rbpf.filter.num_particles");
        app.add_option("--minimum-score", minimum_score, "overrides rbpf.filter.minimum_score");
        app.add_option("--seed", seed, "overrides rbpf.filter.seed");
        app.add_option("--steps-out", steps_out, "one CSV line per filter step (N_eff, resampling, best particle, ...)");
      });
}
