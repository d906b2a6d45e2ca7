// cairn-bench-landmarks: EKF-SLAM and the FastSLAM particle filter on Victoria Park and on a
// seeded simulated pole world, against the optimised landmark graph (Victoria Park) and the
// ground truth (simulation), with timing. Prints tables and writes JSON:
//
//   cairn-bench-landmarks [--data DIR (CMake's CAIRN_DATA_DIR)] [--json out.json]
//                         [--tune-seeds 1,2,3] [--report-seeds 4,...,13] [--particles 50]
//
// The one parameter chosen here is the filters' odometry noise: a scale on the default
// odometry motion model (libs/core), picked from a grid by ATE on the tuning part only:
//   Victoria Park: the ATE over the first half of the run; reported over the second half;
//   simulation:    the mean ATE over --tune-seeds; reported over --report-seeds.
// Everything else (association gate, pruning, particles) stays at its default. Victoria
// Park's observation noise is the file's own (its landmark information matrices); its
// sensor field of view and range are the extent of the file's observations.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "eval/ate.h"
#include "io/landmark_graph_reader.h"
#include "landmark_world.h"
#include "landmarks/landmark_graph_optimizer.h"
#include "landmarks/landmark_slam.h"

namespace {

using namespace cairn;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// ATE (SE(2)-aligned RMSE) of estimate[first, last) against reference[first, last).
double ate(const std::vector<Pose2>& estimate, const std::vector<Pose2>& reference, size_t first, size_t last) {
  io::Trajectory e, r;
  for (size_t k = first; k < last; ++k) {
    e.push_back({static_cast<Utime>(k) * 100000, estimate[k]});
    r.push_back({static_cast<Utime>(k) * 100000, reference[k]});
  }
  return eval::evaluateAte(e, r, eval::LookupOptions{}).rmse_m;
}

struct Run {
  std::vector<Pose2> poses;  // after every step
  double seconds = 0.0;
  int landmarks = 0;
  landmarks::UpdateSummary summary;
};

Run runFilter(const landmarks::LandmarkSlamOptions& options, const std::vector<bench::LandmarkStep>& steps) {
  Run run;
  const auto start = Clock::now();
  auto filter = landmarks::makeLandmarkSlam(options, Pose2());
  for (const auto& s : steps) {
    filter->predict(s.odometry_increment, 0.1);
    run.summary.add(filter->update(s.scan));
    run.poses.push_back(filter->pose());
  }
  run.seconds = seconds(start);
  run.landmarks = static_cast<int>(filter->landmarks().size());
  return run;
}

std::vector<Pose2> deadReckoning(const std::vector<bench::LandmarkStep>& steps) {
  std::vector<Pose2> poses;
  Pose2 p;
  for (const auto& s : steps) poses.push_back(p = p * s.odometry_increment);
  return poses;
}

std::vector<Pose2> truthOf(const std::vector<bench::LandmarkStep>& steps) {
  std::vector<Pose2> t;
  for (const auto& s : steps) t.push_back(s.truth);
  return t;
}

landmarks::LandmarkSlamOptions filterOptions(const std::string& algorithm, double motion_scale, bool known_ids,
                                             int particles) {
  landmarks::LandmarkSlamOptions o;
  o.algorithm = algorithm;
  o.motion.translation_per_translation *= motion_scale;
  o.motion.translation_per_rotation *= motion_scale;
  o.motion.rotation_per_translation *= motion_scale;
  o.motion.rotation_per_rotation *= motion_scale;
  o.association.use_known_ids = known_ids;
  o.fastslam.particles = particles;
  return o;
}

const std::vector<double> kMotionScales = {0.03, 0.1, 0.3, 1.0};

// ------------------------------------------------------------------------------ Victoria Park

struct VictoriaPark {
  std::vector<bench::LandmarkStep> steps;  // truth = the optimised graph's pose
  landmarks::LandmarkGraphResult optimisation;
  double optimisation_s = 0.0;
  double max_range_m = 0.0;
};

VictoriaPark loadVictoriaPark(const std::string& path) {
  auto read = io::readLandmarkGraph(path, io::LandmarkGraphFormat::kIsam);
  io::LandmarkGraph graph = read.graph;
  VictoriaPark vp;
  // The odometry chain in file order; observations grouped by pose.
  std::map<int64_t, std::vector<const io::LandmarkEdge*>> seen_from;
  for (const auto& e : read.graph.landmark_edges) seen_from[e.pose].push_back(&e);
  double min_bearing = 0.0, max_bearing = 0.0;
  for (const auto& e : read.graph.landmark_edges) {
    vp.max_range_m = std::max(vp.max_range_m, e.p_pose_landmark.norm());
    const double b = std::atan2(e.p_pose_landmark.y(), e.p_pose_landmark.x());
    min_bearing = std::min(min_bearing, b);
    max_bearing = std::max(max_bearing, b);
  }
  const auto start = Clock::now();
  vp.optimisation = landmarks::optimizeLandmarkGraph(landmarks::LandmarkGraphOptions{}, &graph);
  vp.optimisation_s = seconds(start);
  if (!vp.optimisation.ok) throw std::runtime_error("victoria park: " + vp.optimisation.error);
  const Pose2 origin = graph.poses.vertices.at(read.graph.poses.edges.front().from);
  auto stepAt = [&](int64_t pose, const Pose2& increment) {
    bench::LandmarkStep s;
    s.odometry_increment = increment;
    s.truth = origin.inverse() * graph.poses.vertices.at(pose);
    s.scan.max_range_m = vp.max_range_m;
    s.scan.min_bearing_rad = min_bearing;
    s.scan.max_bearing_rad = max_bearing;
    for (const io::LandmarkEdge* e : seen_from[pose]) {
      landmarks::LandmarkObservation o;
      const double r = e->p_pose_landmark.norm();
      o.z = {r, std::atan2(e->p_pose_landmark.y(), e->p_pose_landmark.x())};
      // An isotropic position covariance sigma^2 I is (sigma^2, sigma^2 / r^2) in range and bearing.
      const double sigma = std::sqrt(e->information.inverse().trace() / 2.0);
      o.range_sigma_m = sigma;
      o.bearing_sigma_rad = sigma / std::max(r, 1e-3);
      o.id = e->landmark;
      s.scan.observations.push_back(o);
    }
    return s;
  };
  vp.steps.push_back(stepAt(read.graph.poses.edges.front().from, Pose2()));
  for (const auto& e : read.graph.poses.edges) vp.steps.push_back(stepAt(e.to, e.T_from_to));
  return vp;
}

// ------------------------------------------------------------------------------ main

std::vector<uint64_t> parseSeeds(const std::string& text) {
  std::vector<uint64_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) seeds.push_back(std::stoull(item));
  return seeds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"EKF-SLAM and FastSLAM on Victoria Park and a simulated pole world"};
  std::string data = CAIRN_DATA_DIR, json_path, tune = "1,2,3", report = "4,5,6,7,8,9,10,11,12,13";
  int particles = 50;
  app.add_option("--data", data, "the shared data directory");
  app.add_option("--json", json_path, "write the results here");
  app.add_option("--tune-seeds", tune, "simulation seeds the motion noise is chosen on");
  app.add_option("--report-seeds", report, "simulation seeds reported");
  app.add_option("--particles", particles, "FastSLAM particles");
  CLI11_PARSE(app, argc, argv);
  nlohmann::json out;
  const std::vector<std::string> algorithms = {"ekf", "fastslam"};

  // Victoria Park.
  const std::string vp_path = data + "/isam-2d/victoriaPark.txt";
  std::ifstream probe(vp_path);
  if (probe) {
    const VictoriaPark vp = loadVictoriaPark(vp_path);
    const auto reference = truthOf(vp.steps);
    const size_t n = vp.steps.size(), half = n / 2;
    out["victoria_park"]["optimisation"] = {{"seconds", vp.optimisation_s}, {"chi2_initial", vp.optimisation.chi2_initial},
                                            {"chi2_final", vp.optimisation.chi2_final},
                                            {"poses", vp.optimisation.num_poses}, {"landmarks", vp.optimisation.num_landmarks}};
    const auto odo = deadReckoning(vp.steps);
    std::printf("Victoria Park (%zu poses, %d landmarks): batch optimisation %.2f s, chi2 %.0f -> %.0f (%s)\n", n,
                vp.optimisation.num_landmarks, vp.optimisation_s, vp.optimisation.chi2_initial, vp.optimisation.chi2_final,
                vp.optimisation.summary.oneLine().c_str());
    std::printf("  reference: the optimised graph; ATE = SE(2)-aligned position RMSE\n");
    std::printf("  %-9s %-6s %-8s | %-10s %-12s %-10s %-9s %-7s %-7s\n", "filter", "assoc", "scale", "ATE 1st/m",
                "ATE 2nd/m *", "ATE all/m", "final/m", "lmarks", "time/s");
    std::printf("  %-9s %-6s %-8s | %-10.3f %-12.3f %-10.3f %-9.3f %-7s %-7s\n", "odometry", "-", "-", ate(odo, reference, 0, half),
                ate(odo, reference, half, n), ate(odo, reference, 0, n), (odo.back().translation() - reference.back().translation()).norm(), "-", "-");
    out["victoria_park"]["odometry"] = {{"ate_first_half_m", ate(odo, reference, 0, half)}, {"ate_second_half_m", ate(odo, reference, half, n)},
                                        {"ate_m", ate(odo, reference, 0, n)}};
    for (const auto& algorithm : algorithms) {
      for (bool known : {false, true}) {
        const std::string assoc = known ? "ids" : "gate";
        double best_scale = 0.0, best_ate = 1e300;
        for (double scale : kMotionScales) {
          const Run r = runFilter(filterOptions(algorithm, scale, known, particles), vp.steps);
          const double a1 = ate(r.poses, reference, 0, half);
          nlohmann::json row = {{"scale", scale}, {"ate_first_half_m", a1}, {"ate_second_half_m", ate(r.poses, reference, half, n)},
                                {"ate_m", ate(r.poses, reference, 0, n)},
                                {"final_m", (r.poses.back().translation() - reference.back().translation()).norm()},
                                {"landmarks", r.landmarks}, {"seconds", r.seconds}, {"created", r.summary.created},
                                {"agree", r.summary.agree}, {"disagree", r.summary.disagree}};
          out["victoria_park"]["runs"][algorithm][assoc].push_back(row);
          std::printf("  %-9s %-6s %-8.2f | %-10.3f %-12.3f %-10.3f %-9.3f %-7d %-7.2f\n", algorithm.c_str(), assoc.c_str(), scale, a1,
                      row["ate_second_half_m"].get<double>(), row["ate_m"].get<double>(), row["final_m"].get<double>(), r.landmarks,
                      r.seconds);
          if (a1 < best_ate) best_ate = a1, best_scale = scale;
        }
        out["victoria_park"]["chosen_scale"][algorithm][assoc] = best_scale;
        std::printf("  -> %s/%s: scale %.2f chosen on the first half\n", algorithm.c_str(), assoc.c_str(), best_scale);
      }
    }
    std::printf("  * reported column (the scale is chosen by the 1st-half column)\n\n");
  } else {
    std::printf("skip Victoria Park: %s not found\n\n", vp_path.c_str());
  }

  // Simulated pole worlds.
  const auto tune_seeds = parseSeeds(tune), report_seeds = parseSeeds(report);
  struct Cell {
    double ate_sum = 0.0, final_sum = 0.0, seconds_sum = 0.0;
    int runs = 0, disagree = 0, agree = 0;
  };
  // results[algorithm][scale] on the tuning seeds and on the report seeds.
  std::map<std::string, std::map<double, Cell>> tuned, reported;
  Cell odometry_tune, odometry_report;
  for (const auto* seeds : {&tune_seeds, &report_seeds}) {
    const bool tuning = seeds == &tune_seeds;
    for (uint64_t seed : *seeds) {
      bench::WorldDraw draw;
      std::vector<Eigen::Vector2d> poles;
      const auto steps = bench::simulateLandmarkWorld(seed, &draw, &poles);
      const auto truth = truthOf(steps);
      const auto odo = deadReckoning(steps);
      Cell& oc = tuning ? odometry_tune : odometry_report;
      oc.ate_sum += ate(odo, truth, 0, truth.size());
      oc.final_sum += (odo.back().translation() - truth.back().translation()).norm();
      ++oc.runs;
      nlohmann::json world = {{"seed", seed}, {"tuning", tuning}, {"odometry_scale", draw.odometry_scale},
                              {"clutter_probability", draw.clutter_probability}, {"fov_deg", radToDeg(draw.fov_rad)},
                              {"mount", {draw.T_base_sensor.x(), draw.T_base_sensor.y()}}, {"poles", draw.poles},
                              {"steps", steps.size()}};
      for (const auto& algorithm : algorithms) {
        for (double scale : kMotionScales) {
          const Run r = runFilter(filterOptions(algorithm, scale, false, particles), steps);
          Cell& c = (tuning ? tuned : reported)[algorithm][scale];
          const double a = ate(r.poses, truth, 0, truth.size());
          c.ate_sum += a;
          c.final_sum += (r.poses.back().translation() - truth.back().translation()).norm();
          c.seconds_sum += r.seconds;
          c.agree += r.summary.agree;
          c.disagree += r.summary.disagree;
          ++c.runs;
          world["runs"][algorithm].push_back({{"scale", scale}, {"ate_m", a}, {"seconds", r.seconds}, {"landmarks", r.landmarks}});
        }
      }
      out["simulation"]["worlds"].push_back(world);
    }
  }
  std::printf("Simulated pole worlds: tuned on seeds %s, reported on seeds %s (ground truth; ATE = aligned RMSE)\n",
              tune.c_str(), report.c_str());
  std::printf("  %-9s %-8s | %-14s | %-14s %-14s %-12s %-9s\n", "filter", "scale", "tune ATE/m", "report ATE/m", "report final/m",
              "wrong assoc", "time/s");
  std::printf("  %-9s %-8s | %-14.3f | %-14.3f %-14.3f %-12s %-9s\n", "odometry", "-", odometry_tune.ate_sum / odometry_tune.runs,
              odometry_report.ate_sum / odometry_report.runs, odometry_report.final_sum / odometry_report.runs, "-", "-");
  for (const auto& algorithm : algorithms) {
    double best_scale = 0.0, best = 1e300;
    for (double scale : kMotionScales) {
      const Cell& t = tuned[algorithm][scale];
      const Cell& r = reported[algorithm][scale];
      const double tune_ate = t.ate_sum / std::max(t.runs, 1);
      if (tune_ate < best) best = tune_ate, best_scale = scale;
      const double wrong = static_cast<double>(r.disagree) / std::max(1, r.agree + r.disagree);
      std::printf("  %-9s %-8.2f | %-14.3f | %-14.3f %-14.3f %-12.4f %-9.2f\n", algorithm.c_str(), scale, tune_ate,
                  r.ate_sum / std::max(r.runs, 1), r.final_sum / std::max(r.runs, 1), wrong, r.seconds_sum / std::max(r.runs, 1));
      out["simulation"]["summary"][algorithm].push_back({{"scale", scale}, {"tune_ate_m", tune_ate},
                                                         {"report_ate_m", r.ate_sum / std::max(r.runs, 1)},
                                                         {"report_final_m", r.final_sum / std::max(r.runs, 1)},
                                                         {"report_wrong_association_share", wrong},
                                                         {"report_seconds_mean", r.seconds_sum / std::max(r.runs, 1)}});
    }
    out["simulation"]["chosen_scale"][algorithm] = best_scale;
    const Cell& r = reported[algorithm][best_scale];
    std::printf("  -> %s: scale %.2f chosen on the tuning seeds; report-seed ATE %.3f m\n", algorithm.c_str(), best_scale,
                r.ate_sum / std::max(r.runs, 1));
  }
  out["simulation"]["odometry"] = {{"tune_ate_m", odometry_tune.ate_sum / odometry_tune.runs},
                                   {"report_ate_m", odometry_report.ate_sum / odometry_report.runs}};
  out["particles"] = particles;
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
  return 0;
}
