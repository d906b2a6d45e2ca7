#include "trials.h"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <random>

namespace cairn::bench {
namespace {

// CPU time of this thread: on a shared machine, wall time would count the other jobs too.
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

double secondsSince(double start) { return Clock::now() - start; }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double errorAt(const localization::Localizer& localizer, const Pose2& truth) {
  const auto e = localizer.estimate();
  return e.valid ? (e.T_map_base.translation() - truth.translation()).norm() : 1e9;
}

// The first index after which every error is below the threshold; npos if none.
size_t settledFrom(const std::vector<double>& errors, double threshold) {
  size_t from = errors.size();
  for (size_t i = errors.size(); i-- > 0;) {
    if (errors[i] >= threshold) break;
    from = i;
  }
  return from == errors.size() ? std::string::npos : from;
}

localization::Amcl makeAmcl(const SimRun& run, const localization::LocalizerOptions& options, int n,
                            const std::string& model) {
  localization::AmclOptions o = options.amcl;
  o.min_particles = o.max_particles = n;
  o.sensor.model = model;
  return localization::Amcl(o, run.map, localization::UpdateGate{0.0, 0.0});
}

}  // namespace

nlohmann::json updateCost(const SimRun& run, const localization::LocalizerOptions& options) {
  nlohmann::json out;
  const auto beams_of = [&](size_t k) { return localization::selectBeams(run.frames[k].scan, run.T_base_laser, options.beams); };
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.25, 0.25, 0.07).asDiagonal();
  std::printf("\nUpdate cost, one core (thread CPU time), %d beams per scan (likelihood field):\n", options.beams.max_beams);
  std::printf("| particles | weigh µs/particle | full update µs/particle | full update ms |\n|---|---|---|---|\n");
  std::vector<std::pair<int, double>> update_ms;
  for (int n : {500, 1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000}) {
    auto amcl = makeAmcl(run, options, n, "likelihood_field");
    amcl.setInitialPose(run.frames[0].T_world_base, cov);
    const auto beams = beams_of(0);
    int reps = 0;
    auto start = Clock::now();
    while (secondsSince(start) < 0.3 || reps < 3) {
      amcl.weigh(beams);
      ++reps;
    }
    const double weigh_us = 1e6 * secondsSince(start) / reps / n;
    // Whole updates (motion model, weighing, KLD resampling, estimate) along the run.
    amcl.setInitialPose(run.frames[0].T_world_base, cov);
    std::vector<localization::ScanBeams> frames;
    for (size_t k = 0; k < 40; ++k) frames.push_back(beams_of(k * 5));
    start = Clock::now();
    for (size_t k = 0; k < frames.size(); ++k) amcl.addScan(0, run.frames[k * 5].T_odom_base, frames[k]);
    const double full_s = secondsSince(start) / static_cast<double>(frames.size());
    const double full_us = 1e6 * full_s / n;
    update_ms.emplace_back(n, 1e3 * full_s);
    std::printf("| %d | %.3f | %.3f | %.2f |\n", n, weigh_us, full_us, 1e3 * full_s);
    out["rows"].push_back({{"particles", n}, {"weigh_us_per_particle", weigh_us}, {"update_us_per_particle", full_us},
                           {"update_ms", 1e3 * full_s}});
  }
  // The beam model at a small count, as a same-run baseline for the likelihood field.
  auto beam = makeAmcl(run, options, 500, "beam");
  beam.setInitialPose(run.frames[0].T_world_base, cov);
  const auto beams = beams_of(0);
  int reps = 0;
  const auto start = Clock::now();
  while (secondsSince(start) < 0.3 || reps < 3) {
    beam.weigh(beams);
    ++reps;
  }
  const double beam_us = 1e6 * secondsSince(start) / reps / 500;
  const double field_us = out["rows"][0]["weigh_us_per_particle"].get<double>();
  // The largest count whose measured update fits 100 ms, interpolated between measured rows.
  int max_at_10hz = 0;
  for (size_t i = 0; i < update_ms.size(); ++i) {
    const auto [n, ms] = update_ms[i];
    if (ms <= 100.0) {
      max_at_10hz = n;
    } else {
      const auto [n0, ms0] = i > 0 ? update_ms[i - 1] : std::pair<int, double>{0, 0.0};
      if (i > 0 && update_ms[i - 1].second <= 100.0) max_at_10hz = static_cast<int>(n0 + (n - n0) * (100.0 - ms0) / (ms - ms0));
      break;
    }
  }
  std::printf("beam model: %.3f µs/particle (%.1fx the likelihood field)\n", beam_us, beam_us / field_us);
  const bool all_fit = update_ms.back().second <= 100.0;
  std::printf("largest particle count at 10 Hz on one core (a whole update within 100 ms, interpolated between "
              "measured counts): %s%d\n", all_fit ? "at least " : "", max_at_10hz);
  out["max_particles_at_10hz_is_lower_bound"] = all_fit;
  out["beam_model_weigh_us_per_particle"] = beam_us;
  out["beam_over_likelihood_field"] = beam_us / field_us;
  out["max_particles_at_10hz"] = max_at_10hz;
  return out;
}

nlohmann::json globalLocalization(const SimRun& run, const LocalizerMaker& make,
                                  const localization::BeamSelectionOptions& beams, int starts, double window_s) {
  const size_t window = static_cast<size_t>(window_s * 10.0);
  std::mt19937_64 rng(2026);
  std::uniform_int_distribution<size_t> pick(0, run.frames.size() - window - 1);
  nlohmann::json out;
  std::vector<double> distances, seconds, wall;
  int successes = 0;
  for (int trial = 0; trial < starts; ++trial) {
    const size_t k0 = pick(rng);
    auto localizer = make(trial + 1);
    localizer->startGlobalLocalization();
    std::vector<double> errors;
    const auto start = Clock::now();
    for (size_t k = k0; k < k0 + window; ++k) {
      const SimFrame& f = run.frames[k];
      localizer->addScan(f.scan.utime, f.T_odom_base, localization::selectBeams(f.scan, run.T_base_laser, beams));
      errors.push_back(errorAt(*localizer, f.T_world_base));
    }
    wall.push_back(secondsSince(start));
    const size_t settled = settledFrom(errors, 0.2);
    // A success settles with at least a tenth of the window left to show it stays.
    const bool ok = settled != std::string::npos && settled + window / 10 < window;
    nlohmann::json row{{"start_frame", k0}, {"success", ok}};
    if (ok) {
      ++successes;
      distances.push_back(distanceDriven(run, k0, k0 + settled));
      seconds.push_back(settled / 10.0);
      row["distance_m"] = distances.back();
      row["time_s"] = seconds.back();
    }
    out["trials"].push_back(row);
  }
  out["successes"] = successes;
  out["starts"] = starts;
  out["median_distance_m"] = median(distances);
  out["median_time_s"] = median(seconds);
  out["wall_s_per_trial"] = median(wall);
  return out;
}

nlohmann::json kidnapping(const SimRun& run, const LocalizerMaker& make, const localization::BeamSelectionOptions& beams,
                          int trials, double window_s) {
  const size_t window = static_cast<size_t>(window_s * 10.0);
  const size_t settle = 100;
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<size_t> pick_start(0, run.frames.size() / 2 - settle - 1);
  nlohmann::json out;
  std::vector<double> recover_s, detect_s;
  int recovered = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const size_t a = pick_start(rng);
    std::uniform_int_distribution<size_t> pick_jump(a + settle + 300, run.frames.size() - window - 1);
    const size_t b = pick_jump(rng);
    auto localizer = make(trial + 1);
    localizer->setInitialPose(run.frames[a].T_world_base, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    Pose2 T_odom_fed = run.frames[a].T_odom_base;
    const auto feed = [&](size_t k, bool continue_odometry) {
      const SimFrame& f = run.frames[k];
      if (continue_odometry) T_odom_fed = T_odom_fed * run.frames[k - 1].T_odom_base.between(f.T_odom_base);
      localizer->addScan(f.scan.utime, T_odom_fed, localization::selectBeams(f.scan, run.T_base_laser, beams));
      return errorAt(*localizer, f.T_world_base);
    };
    feed(a, false);
    for (size_t k = a + 1; k < a + settle; ++k) feed(k, true);
    // The kidnap: the scans jump to frame b; the odometry goes on from where it was.
    std::vector<double> errors;
    double detected = -1.0;
    for (size_t k = b; k < b + window; ++k) {
      errors.push_back(feed(k, k != b));
      if (k == b) continue;
      if (detected < 0 && localizer->status().lost) detected = (k - b) / 10.0;
    }
    const size_t settled = settledFrom(errors, 0.2);
    const bool ok = settled != std::string::npos && settled + window / 10 < window;
    nlohmann::json row{{"from_frame", a + settle}, {"to_frame", b}, {"jump_m", (run.frames[b].T_world_base.translation() -
                                                                               run.frames[a + settle - 1].T_world_base.translation()).norm()},
                       {"recovered", ok}, {"lost_flag_after_s", detected}};
    if (ok) {
      ++recovered;
      recover_s.push_back(settled / 10.0);
      row["recovery_s"] = recover_s.back();
    }
    if (detected >= 0) detect_s.push_back(detected);
    out["trials"].push_back(row);
  }
  out["recovered"] = recovered;
  out["trials_n"] = trials;
  out["median_recovery_s"] = median(recover_s);
  out["median_lost_flag_s"] = median(detect_s);
  return out;
}

}  // namespace cairn::bench
