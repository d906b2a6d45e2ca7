// bench-markers-fusion: marker poses fused with wheel odometry (cairn-localizer's ArUco
// mode: libs/markers/odometry_filter.h) against marker poses alone, at every odometry
// step of a trajectory rendered with image effects the training never saw, with and
// without stretches where the camera sees nothing. Each marker pose arrives `latency`
// odometry steps after its image, as it does live. Prints a Markdown table, writes
// results.json.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/angles.h"
#include "core/time.h"
#include "markers/dataset.h"
#include "markers/localization.h"
#include "markers/metrics.h"
#include "markers/odometry_filter.h"
#include "markers/odometry_model.h"
#include "markers/pose_gate.h"
#include "markers/setup.h"

namespace cairn::markers {
namespace {

using Clock = std::chrono::steady_clock;

struct Scenario {
  std::string name;
  GridSpec region;            // the loop's bounds (step and headings unused)
  int frames = 300;           // camera frames in one loop
  ImageEffects effects;
  int64_t seed = 7778;        // frame i is rendered from seed * 1000003 + i (as bench-markers' held-out loop)
  double blind_period_s = 0;  // every this long the camera sees nothing for blind_s
  double blind_s = 0;
  template <class V> void visit(V& v) {
    v("name", name);
    v("region", region);
    v("frames", frames, options::Range(1, 1000000));
    v("effects", effects);
    v("seed", seed);
    v("blind_period_s", blind_period_s, options::Range(0.0, 1e5));
    v("blind_s", blind_s, options::Range(0.0, 1e5));
  }
};

struct FusionBenchOptions {
  std::string setup_file = "../../configs/markers/setup.yaml";  // relative to this file
  double rate_hz = 10.0;
  int odometry_per_frame = 5;
  int latency_steps = 2;  // odometry steps between an image and its marker pose
  OdometryNoise odometry;
  int64_t odometry_seed = 1;
  AnalyticalOptions analytical;
  PoseGateOptions gate;
  OdometryFilterOptions filter;
  std::vector<Scenario> scenarios;
  template <class V> void visit(V& v) {
    v("setup_file", setup_file);
    v("rate_hz", rate_hz, options::Range(0.1, 1000.0));
    v("odometry_per_frame", odometry_per_frame, options::Range(1, 1000));
    v("latency_steps", latency_steps, options::Range(0, 1000));
    v("odometry", odometry);
    v("odometry_seed", odometry_seed);
    v("analytical", analytical);
    v("gate", gate);
    v("filter", filter);
    v("scenarios", scenarios);
  }
};

// Errors of one estimator at every odometry step it had a pose.
struct Track {
  explicit Track(std::string n) : name(std::move(n)) {}
  std::string name;
  std::vector<Pose2> truth, estimate;
  std::vector<bool> blind;  // the step falls in a blind stretch
  double max_step_excess_m = 0.0;  // largest move of the estimate beyond the truth's own move
  std::optional<Pose2> last_estimate, last_truth;
  void add(const Pose2& t, const Pose2& e, bool is_blind) {
    if (last_estimate) {
      const double excess = (e.translation() - last_estimate->translation()).norm() -
                            (t.translation() - last_truth->translation()).norm();
      max_step_excess_m = std::max(max_step_excess_m, excess);
    }
    last_estimate = e;
    last_truth = t;
    truth.push_back(t);
    estimate.push_back(e);
    blind.push_back(is_blind);
  }
};

nlohmann::json summarise(const Track& track, size_t steps, const std::string& scenario, std::ostream& table) {
  const PoseMetrics m = poseMetrics(track.truth, track.estimate);
  double max_error = 0.0, blind_sum = 0.0;
  int blind_n = 0;
  for (size_t i = 0; i < track.truth.size(); ++i) {
    const double e = (track.truth[i].translation() - track.estimate[i].translation()).norm();
    max_error = std::max(max_error, e);
    if (track.blind[i]) {
      blind_sum += e;
      ++blind_n;
    }
  }
  const double coverage = steps ? double(track.truth.size()) / double(steps) : 0.0;
  std::ostringstream blind;
  if (blind_n) {
    blind << std::fixed << std::setprecision(2) << blind_sum / blind_n * 1e3;
  } else {
    blind << "–";
  }
  table << std::fixed << std::setprecision(2) << "| " << scenario << " | " << track.name << " | " << m.x.mae * 1e3 << " | "
        << m.y.mae * 1e3 << " | " << radToDeg(m.yaw.mae) << " | " << max_error * 1e3 << " | "
        << blind.str() << " | "
        << track.max_step_excess_m * 1e3 << " | " << std::setprecision(1) << 100.0 * coverage << " % |\n";
  return {{"scenario", scenario}, {"estimator", track.name}, {"mae_x_m", m.x.mae}, {"mae_y_m", m.y.mae},
          {"mae_yaw_rad", m.yaw.mae}, {"rmse_x_m", m.x.rmse}, {"rmse_y_m", m.y.rmse}, {"max_error_m", max_error},
          {"mae_position_blind_m", blind_n ? blind_sum / blind_n : 0.0}, {"blind_steps", blind_n},
          {"max_step_excess_m", track.max_step_excess_m}, {"steps_with_pose", track.truth.size()}, {"steps", steps}};
}

nlohmann::json runScenario(const FusionBenchOptions& o, const Scenario& sc, const Setup& setup, std::ostream& table,
                           double* filter_seconds, double* localize_seconds, int64_t* filter_calls, int64_t* frames) {
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  const AnalyticalLocalizer localizer(*setup.layout, *setup.camera, o.analytical);
  const auto poses = trajectoryPoses(sc.region, sc.frames * o.odometry_per_frame);
  const double step_s = 1.0 / (o.rate_hz * o.odometry_per_frame);
  OdometryModel odometry(o.odometry, static_cast<uint64_t>(o.odometry_seed));
  OdometryFilter filter(o.filter);
  PoseGate gate(o.gate);
  Track fused{"markers + odometry"}, held{"markers only, last pose held"}, at_frames{"markers only, at its frames"},
      dead{"odometry only (from the first pose)"};
  std::optional<Pose2> last_marker, T_map_odom_start;
  struct Pending {
    size_t due;
    LocalizationResult result;
    Pose2 T_odom_base;
    Pose2 truth;
  };
  std::vector<Pending> pending;
  std::vector<Pose2> T_odom(poses.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    const double t_s = static_cast<double>(k) * step_s;
    const bool blind = sc.blind_period_s > 0 && std::fmod(t_s, sc.blind_period_s) >= sc.blind_period_s - sc.blind_s;
    T_odom[k] = odometry.step(poses[k]);
    auto t0 = Clock::now();
    filter.addOdometry(T_odom[k]);
    *filter_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++*filter_calls;
    if (k % static_cast<size_t>(o.odometry_per_frame) == 0) {
      const uint64_t frame = k / static_cast<size_t>(o.odometry_per_frame);
      const uint64_t seed = static_cast<uint64_t>(sc.seed) * 1'000'003ULL + frame;
      cv::Mat image;
      if (blind) {
        image = cv::Mat(setup.camera->size(), CV_8U, cv::Scalar(25));
        applyEffects(sc.effects, seed, {}, &image);
      } else {
        image = renderer.render(poses[k], sc.effects, seed);
      }
      const DetectionResult detection = detector.detect(image);
      t0 = Clock::now();
      const LocalizationResult result = localizer.localize(detection.markers);
      *localize_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      ++*frames;
      if (result.ok()) pending.push_back({k + static_cast<size_t>(o.latency_steps), result, T_odom[k], poses[k]});
    }
    for (auto it = pending.begin(); it != pending.end();) {
      if (it->due > k) {
        ++it;
        continue;
      }
      OdometryFilter::Update update;
      t0 = Clock::now();
      filter.addMarkerPose(it->result.T_field_base, it->result.covariance, it->T_odom_base, &update);
      *filter_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      ++*filter_calls;
      if (gate.accept(secondsToUtime(t_s), it->result.T_field_base)) {
        last_marker = it->result.T_field_base;
        at_frames.add(it->truth, it->result.T_field_base, false);
      }
      it = pending.erase(it);
    }
    if (filter.valid()) {
      if (!T_map_odom_start) T_map_odom_start = filter.T_map_odom();
      fused.add(poses[k], filter.T_map_base(), blind);
      dead.add(poses[k], *T_map_odom_start * T_odom[k], blind);
    }
    if (last_marker) held.add(poses[k], *last_marker, blind);
  }
  nlohmann::json out = nlohmann::json::array();
  for (const Track* track : {&fused, &held, &dead}) out.push_back(summarise(*track, poses.size(), sc.name, table));
  out.push_back(summarise(at_frames, static_cast<size_t>(sc.frames), sc.name, table));
  out.back()["note"] = "errors at the frames' own stamps; coverage over frames";
  return out;
}

}  // namespace
}  // namespace cairn::markers

int main(int argc, char** argv) {
  using namespace cairn::markers;
  CLI::App app{"bench-markers-fusion: marker poses with and without odometry, at every odometry step"};
  std::string config = "bench/markers/fusion.yaml", out_dir = "build/bench-markers-fusion";
  app.add_option("--config", config, "bench config")->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "where results.json goes");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto options = cairn::options::loadFile<FusionBenchOptions>(config);
    const Setup setup = loadSetupFile((std::filesystem::path(config).parent_path() / options.setup_file).string());
    std::filesystem::create_directories(out_dir);
    std::ostringstream table;
    table << "| trajectory | estimator | MAE x mm | MAE y mm | MAE θ ° | max error mm | MAE while blind mm | "
             "largest jump mm | steps with pose |\n|---|---|---|---|---|---|---|---|---|\n";
    nlohmann::json results = {{"config", config}, {"rows", nlohmann::json::array()}};
    double filter_s = 0, localize_s = 0;
    int64_t filter_calls = 0, frames = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& scenario : options.scenarios) {
      for (auto& row : runScenario(options, scenario, setup, table, &filter_s, &localize_s, &filter_calls, &frames)) {
        results["rows"].push_back(row);
      }
      std::cerr << scenario.name << " done after "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    }
    const double filter_us = 1e6 * filter_s / std::max<int64_t>(filter_calls, 1);
    const double localize_us = 1e6 * localize_s / std::max<int64_t>(frames, 1);
    results["filter_us_per_call"] = filter_us;
    results["planar_us_per_frame"] = localize_us;
    std::cout << table.str() << "\nFilter: " << std::fixed << std::setprecision(2) << filter_us
              << " µs per odometry step or marker pose, " << std::setprecision(4) << filter_us / localize_us
              << " × the marker localizer's " << std::setprecision(0) << localize_us << " µs per frame (same run).\n";
    std::ofstream(out_dir + "/results.json") << results.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
