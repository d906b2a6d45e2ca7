#include "sim_bench.h"

#include <cstdio>
#include <sstream>

#include "core/options.h"
#include "estimates.h"
#include "log_runs.h"
#include "sim/sim_options.h"
#include "tracks.h"

namespace cairn::bench {
namespace {

const char* const kPreset = "configs/sim/fusion_slip_vibration.yaml";
constexpr double kVibrationStart_s = 100.0, kVibrationEnd_s = 160.0;
constexpr double kVibrationGyro_radps = 0.1, kVibrationAccel_mps2 = 1.0;
const std::vector<FilterRun> kFilters = {
    {"EKF", "configs/fusion.yaml"}, {"UKF", "configs/fusion/ukf.yaml"}, {"AUKF", "configs/fusion/aukf.yaml"}};

struct Interval {
  Utime t0, t1;
};

// When the true robot is on a slippery floor, from the preset's own slip regions.
std::vector<Interval> slipPassages(const Track& truth, const sim::EffectsOptions& effects) {
  std::vector<Interval> passages;
  bool inside = false;
  for (const StampedPose& p : truth) {
    const bool now_inside = effects.slipAt(p.pose.x(), p.pose.y()) > 0.0;
    if (now_inside && !inside) passages.push_back({p.utime, p.utime});
    if (now_inside) passages.back().t1 = p.utime;
    inside = now_inside;
  }
  return passages;
}

Drift summedDrift(const Track& estimate, const Track& truth, const std::vector<Interval>& intervals) {
  Drift total;
  for (const Interval& i : intervals) {
    const Drift d = driftBetween(estimate, truth, i.t0, i.t1);
    total.position_m += d.position_m;
    total.yaw_deg += d.yaw_deg;
  }
  return total;
}

}  // namespace

BenchPart simBench(const std::string& out_dir, double duration_s) {
  const std::string clean = out_dir + "/fusion_sim.lcmlog", shaken = out_dir + "/fusion_sim_vibration.lcmlog";
  run(binDir() + "/cairn-sim --config " + kPreset + " --duration " + std::to_string(duration_s) + " -o " + clean,
      out_dir + "/fusion_sim.txt");
  addImuVibration(clean, shaken, kVibrationStart_s, kVibrationEnd_s, kVibrationGyro_radps, kVibrationAccel_mps2, 7);
  const Track truth = readPoseTrack(shaken, "GROUND_TRUTH");
  const Utime t0 = truth.front().utime;
  const std::vector<Interval> vibration{{t0 + secondsToUtime(kVibrationStart_s), t0 + secondsToUtime(kVibrationEnd_s)}};
  const auto preset = options::loadFile<sim::SimOptions>(kPreset);
  const std::vector<Interval> slips = slipPassages(truth, preset.effects);

  const NamedTracks estimates = estimatesFor(kFilters, shaken, out_dir + "/fusion_sim_");

  BenchPart part;
  std::ostringstream md;
  md << "Simulation: `" << kPreset << "`, " << duration_s << " s, IMU vibration " << kVibrationStart_s << "-"
     << kVibrationEnd_s << " s (gyro +" << kVibrationGyro_radps << " rad/s, accel +" << kVibrationAccel_mps2
     << " m/s^2 noise, undeclared), " << slips.size() << " slip passages\n\n"
     << "| estimate | position RMSE m | yaw RMSE deg | final error m | vibration drift m / deg | slip drift m / deg |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& [name, track] : estimates) {
    const TrackErrors e = errorsAgainstTruth(track, truth);
    const Drift v = summedDrift(track, truth, vibration), s = summedDrift(track, truth, slips);
    char row[256];
    std::snprintf(row, sizeof(row), "| %s | %.3f | %.2f | %.3f | %.3f / %.2f | %.3f / %.2f |\n", name.c_str(),
                  e.position_rmse_m, e.yaw_rmse_deg, e.final_position_error_m, v.position_m, v.yaw_deg, s.position_m,
                  s.yaw_deg);
    md << row;
    part.json[name] = {{"position_rmse_m", e.position_rmse_m}, {"yaw_rmse_deg", e.yaw_rmse_deg},
                       {"final_position_error_m", e.final_position_error_m}, {"samples", e.samples},
                       {"vibration_drift_m", v.position_m}, {"vibration_drift_deg", v.yaw_deg},
                       {"slip_drift_m", s.position_m}, {"slip_drift_deg", s.yaw_deg}};
  }
  part.markdown = md.str();
  return part;
}

}  // namespace cairn::bench
