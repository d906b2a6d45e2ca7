// bench-markers: analytical and learned marker localization on the simulated
// RobotAtFactory field. For each pose grid (10, 5, 2.5, 1 mm by default) it renders and
// detects a dataset (written with its manifest), scores the analytical methods on it
// and the MLP by k-fold cross-validation; a Bayesian optimisation picks the MLP's shape
// on one grid; every method is then scored on a held-out trajectory rendered with image
// effects the training never saw. Prints Markdown tables, writes results.json and the
// optimisation trace.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench_options.h"
#include "core/angles.h"
#include "markers/setup.h"

namespace cairn::markers {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Score {
  std::string method, data;
  PoseMetrics metrics;
  double coverage = 0.0;      // frames (or samples) with a pose
  double seconds_per_frame = 0.0;
  double train_seconds = 0.0;
};

Score scoreFrames(const MarkerLocalizer& localizer, const std::vector<Frame>& frames, const std::string& data) {
  std::vector<Pose2> truth, predicted;
  const auto t0 = Clock::now();
  for (const auto& frame : frames) {
    const LocalizationResult result = localizer.localize(frame.detection.markers);
    if (!result.ok()) continue;
    truth.push_back(frame.truth);
    predicted.push_back(result.T_field_base);
  }
  Score s;
  s.method = localizer.name();
  s.data = data;
  s.seconds_per_frame = secondsSince(t0) / std::max<size_t>(frames.size(), 1);
  s.metrics = poseMetrics(truth, predicted);
  s.coverage = frames.empty() ? 0.0 : double(truth.size()) / double(frames.size());
  return s;
}

nlohmann::json toJson(const RegressionMetrics& m) {
  return {{"mae", m.mae}, {"rmse", m.rmse}, {"nrmse", m.nrmse}, {"r2", m.r2}, {"n", m.n}};
}

nlohmann::json toJson(const Score& s) {
  return {{"method", s.method}, {"data", s.data}, {"x", toJson(s.metrics.x)}, {"y", toJson(s.metrics.y)},
          {"yaw", toJson(s.metrics.yaw)}, {"coverage", s.coverage}, {"seconds_per_frame", s.seconds_per_frame},
          {"train_seconds", s.train_seconds}};
}

void printTable(const std::string& title, const std::vector<Score>& scores, double baseline_seconds) {
  std::cout << "\n### " << title << "\n\n"
            << "| method | data | MAE x mm | MAE y mm | MAE θ ° | RMSE x mm | RMSE y mm | RMSE θ ° | NRMSE x | R² x | R² y | R² θ | with pose | time/frame × fused | train s |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : scores) {
    const auto& m = s.metrics;
    std::cout << std::fixed << "| " << s.method << " | " << s.data << " | " << std::setprecision(2) << m.x.mae * 1e3
              << " | " << m.y.mae * 1e3 << " | " << radToDeg(m.yaw.mae) << " | " << m.x.rmse * 1e3 << " | "
              << m.y.rmse * 1e3 << " | " << radToDeg(m.yaw.rmse) << " | " << std::setprecision(4) << m.x.nrmse << " | "
              << m.x.r2 << " | " << m.y.r2 << " | " << m.yaw.r2 << " | " << std::setprecision(1) << 100.0 * s.coverage
              << "% | " << std::setprecision(2)
              << (s.seconds_per_frame > 0 && baseline_seconds > 0 ? s.seconds_per_frame / baseline_seconds : 0.0)
              << " | " << std::setprecision(1) << s.train_seconds << " |\n";
  }
}

std::vector<MarkerSample> subsample(std::vector<MarkerSample> samples, size_t n, uint64_t seed) {
  if (samples.size() <= n) return samples;
  std::shuffle(samples.begin(), samples.end(), std::mt19937_64(seed));
  samples.resize(n);
  return samples;
}

}  // namespace

int run(const std::string& config_path, const std::string& out_dir) {
  const auto options = options::loadFile<BenchOptions>(config_path);
  const std::string setup_path = (std::filesystem::path(config_path).parent_path() / options.setup_file).string();
  const Setup setup = loadSetupFile(setup_path);
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  std::filesystem::create_directories(out_dir + "/datasets");
  nlohmann::json results;
  const uint64_t seed = static_cast<uint64_t>(options.seed);

  std::vector<std::unique_ptr<MarkerLocalizer>> analytical;
  for (const std::string method : {"fused", "pnp", "planar"}) {
    AnalyticalOptions a;
    a.method = method;
    analytical.push_back(std::make_unique<AnalyticalLocalizer>(*setup.layout, *setup.camera, a));
  }

  // Held-out trajectory: other image effects, other seed.
  auto t0 = Clock::now();
  const auto held_out_headings = options.held_out_headings == "grid" ? options.region.headings_rad : std::vector<double>{};
  const auto held_out = renderFrames(trajectoryPoses(options.region, options.held_out_frames, held_out_headings), renderer, detector,
                                     options.held_out_effects, seed + 7777);
  std::cerr << "held-out trajectory: " << held_out.size() << " frames in " << secondsSince(t0) << " s\n";

  std::vector<std::vector<Frame>> grids;
  std::vector<Score> grid_scores;
  nlohmann::json datasets = nlohmann::json::array();
  for (size_t g = 0; g < options.grid_steps_m.size(); ++g) {
    GridSpec grid = options.region;
    grid.step_m = options.grid_steps_m[g];
    const std::string name = "grid_" + std::to_string(static_cast<int>(std::lround(grid.step_m * 1e4))) + "e-4m";
    t0 = Clock::now();
    grids.push_back(renderFrames(gridPoses(grid), renderer, detector, options.training_effects, seed + g));
    const double seconds = secondsSince(t0);
    DatasetManifest manifest;
    manifest.name = name;
    manifest.seed = seed + g;
    manifest.grid = grid;
    manifest.effects = options.training_effects;
    manifest.field_file = setup_path;
    writeDataset(out_dir + "/datasets", manifest, grids.back());
    const size_t samples = samplesFrom(grids.back()).size();
    std::cerr << name << ": " << grids.back().size() << " frames, " << samples << " samples in " << seconds << " s\n";
    datasets.push_back({{"name", name}, {"step_m", grid.step_m}, {"frames", grids.back().size()}, {"samples", samples},
                        {"render_detect_seconds", seconds}});
    for (const auto& localizer : analytical) grid_scores.push_back(scoreFrames(*localizer, grids.back(), name));
  }
  results["datasets"] = datasets;

  // The search: k-fold CV error of the MLP's shape on one grid.
  const size_t bo_grid = std::min<size_t>(static_cast<size_t>(options.bo_grid), grids.size() - 1);
  const auto bo_samples = subsample(samplesFrom(grids[bo_grid]), static_cast<size_t>(options.bo_max_samples), seed);
  nlohmann::json trace = nlohmann::json::array();
  t0 = Clock::now();
  BayesOptOptions bo = options.bo;
  if (!options.search) {
    bo.initial_points = 0;
    bo.iterations = 0;
  }
  auto trials = bayesianOptimise(bo, [&](int layers, int neurons) {
    MlpOptions mlp = options.mlp;
    mlp.hidden_layers = layers;
    mlp.neurons = neurons;
    const auto t1 = Clock::now();
    const PoseMetrics cv = crossValidate(*setup.layout, mlp, bo_samples, options.folds, seed);
    const double seconds = secondsSince(t1);
    trace.push_back({{"layers", layers}, {"neurons", neurons}, {"objective", cv.objective()}, {"cv_seconds", seconds},
                     {"x", toJson(cv.x)}, {"y", toJson(cv.y)}, {"yaw", toJson(cv.yaw)}});
    std::cerr << "  BO trial " << trace.size() << ": " << layers << " x " << neurons << " -> " << cv.objective() << " ("
              << seconds << " s)\n";
    return cv.objective();
  });
  const double bo_seconds = secondsSince(t0);
  for (size_t i = 0; i < trials.size() && i < trace.size(); ++i) {
    trace[i]["initial"] = trials[i].initial;
    trace[i]["expected_improvement"] = trials[i].expected_improvement;
  }
  if (trials.empty()) trials.push_back({options.mlp.hidden_layers, options.mlp.neurons, 0.0, 0.0, false});
  const auto best = *std::min_element(trials.begin(), trials.end(),
                                      [](const auto& a, const auto& b) { return a.objective < b.objective; });
  results["bo"] = {{"grid", grids.empty() ? "" : datasets[bo_grid]["name"]}, {"samples", bo_samples.size()},
                   {"seconds", bo_seconds}, {"best_layers", best.layers}, {"best_neurons", best.neurons},
                   {"best_objective", best.objective}, {"trace", trace}};
  std::ofstream(out_dir + "/bo_trace.json") << trace.dump(2) << '\n';

  // The chosen shape on every grid: k-fold CV there, then trained on all of it and
  // scored on the held-out trajectory.
  MlpOptions chosen = options.mlp;
  chosen.hidden_layers = best.layers;
  chosen.neurons = best.neurons;
  std::vector<Score> held_out_scores;
  for (const auto& localizer : analytical) held_out_scores.push_back(scoreFrames(*localizer, held_out, "held-out"));
  for (size_t g = 0; g < grids.size(); ++g) {
    const std::string name = datasets[g]["name"];
    const auto samples = samplesFrom(grids[g]);
    Score cv_score;
    cv_score.method = "mlp (" + std::to_string(options.folds) + "-fold CV, per marker)";
    cv_score.data = name;
    t0 = Clock::now();
    cv_score.metrics = crossValidate(*setup.layout, chosen, samples, options.folds, seed);
    cv_score.train_seconds = secondsSince(t0);
    cv_score.coverage = 1.0;
    grid_scores.push_back(cv_score);

    MlpModel model(*setup.layout, chosen);
    t0 = Clock::now();
    model.train(samples);
    const double train_seconds = secondsSince(t0);
    model.save(out_dir + "/mlp_" + name);
    MlpLocalizer localizer(*setup.layout, model);
    Score s = scoreFrames(localizer, held_out, "held-out");
    s.method = "mlp trained on " + name;
    s.train_seconds = train_seconds;
    held_out_scores.push_back(s);
    std::cerr << name << ": MLP CV and training done (" << train_seconds << " s to train)\n";
  }
  const double fused_seconds = held_out_scores.front().seconds_per_frame;
  printTable("Each grid (analytical: every frame; MLP: per-marker samples, k-fold CV)", grid_scores, fused_seconds);
  printTable("Held-out trajectory with unseen image effects (" + std::to_string(held_out.size()) + " frames)",
             held_out_scores, fused_seconds);
  if (!options.search) {
    std::cout << "\nNo search: the MLP shape is mlp's own, " << best.layers << " x " << best.neurons << "\n";
  } else std::cout << "\nBO: " << trials.size() << " trials (" << options.bo.initial_points << " initial) on " << bo_samples.size()
            << " samples in " << std::setprecision(0) << bo_seconds << " s; best " << best.layers << " hidden layers x "
            << best.neurons << " neurons, objective " << std::setprecision(4) << best.objective << "\n";

  nlohmann::json grid_json = nlohmann::json::array(), held_json = nlohmann::json::array();
  for (const auto& s : grid_scores) grid_json.push_back(toJson(s));
  for (const auto& s : held_out_scores) held_json.push_back(toJson(s));
  results["grids"] = grid_json;
  results["held_out"] = held_json;
  std::ofstream(out_dir + "/results.json") << results.dump(2) << '\n';
  return 0;
}

}  // namespace cairn::markers

int main(int argc, char** argv) {
  CLI::App app("bench-markers: analytical and learned ArUco localization on the simulated field");
  std::string config = "bench/markers/bench.yaml", out = "bench/markers/out";
  app.add_option("--config", config, "bench options (YAML)");
  app.add_option("--out", out, "output folder for datasets, models, results.json and bo_trace.json");
  CLI11_PARSE(app, argc, argv);
  try {
    return cairn::markers::run(config, out);
  } catch (const std::exception& e) {
    std::cerr << "bench-markers: " << e.what() << "\n";
    return 2;
  }
}
