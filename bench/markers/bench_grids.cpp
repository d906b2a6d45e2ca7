// bench-markers-grids: the study's per-grid optimisation (its Tables 6-7) for the
// per-marker MLP. For each pose grid (10, 5, 2.5, 1 mm over the patch at its headings):
// a non-optimised baseline shape; a Bayesian optimisation of the shape (hidden layers x
// neurons) on that grid's 5-fold CV objective; and the shape the 10 mm grid's search
// chose, transferred unchanged. Every row: CV on the grid (what the search saw) and the
// held-out trajectory (positions off every grid, image effects never trained on; what
// is reported), the per-cent change against the baseline, and the search time.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "bench_common.h"
#include "bench_options.h"
#include "core/angles.h"
#include "markers/setup.h"

namespace cairn::markers {
namespace {

struct GridRow {
  std::string grid, kind;  // baseline, optimised, transferred
  int layers = 0, neurons = 0;
  PoseMetrics cv;
  SplitScore held_out;
  double search_seconds = 0.0, train_seconds = 0.0;
};

LearnedModelOptions studyMlp(const MlpOptions& mlp, int layers, int neurons) {
  LearnedModelOptions o;
  o.concept = "per_marker";
  o.per_marker = {"one_hot", false, "field"};
  o.regressor.kind = "mlp";
  o.regressor.mlp = mlp;
  o.regressor.mlp.hidden_layers = layers;
  o.regressor.mlp.neurons = neurons;
  return o;
}

std::string change(double value, double baseline) {
  return baseline > 0 ? (value >= baseline ? "+" : "") + fixed(100.0 * (value - baseline) / baseline, 1) + " %" : "–";
}

}  // namespace

int run(const std::string& config_path, const std::string& out_dir, const std::string& commit) {
  const auto options = options::loadFile<GridBenchOptions>(config_path);
  if (options.grid_steps_m.empty()) throw options::Error(config_path + ": grid_steps_m: at least one grid");
  const std::string setup_path = (std::filesystem::path(config_path).parent_path() / options.setup_file).string();
  const Setup setup = loadSetupFile(setup_path);
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  std::filesystem::create_directories(out_dir);
  const uint64_t seed = static_cast<uint64_t>(options.seed);
  const auto held_out = renderFrames(trajectoryPoses(options.region, options.held_out_frames, options.region.headings_rad),
                                     renderer, detector, options.held_out_effects, seed + 7777);

  std::vector<GridRow> rows;
  nlohmann::json results = {{"config", config_path}, {"commit", commit}}, traces = nlohmann::json::array();
  std::pair<int, int> coarse_best{0, 0};
  for (size_t g = 0; g < options.grid_steps_m.size(); ++g) {
    GridSpec grid = options.region;
    grid.step_m = options.grid_steps_m[g];
    std::ostringstream label;
    label << std::lround(grid.step_m * 1e5) / 100.0 << " mm";  // 10, 5, 2.5, 1: no trailing zeros
    const std::string name = label.str();
    auto t0 = Clock::now();
    const auto frames = renderFrames(gridPoses(grid), renderer, detector, options.training_effects, seed + g);
    std::cerr << name << ": " << frames.size() << " frames, " << markerSamples(frames) << " samples in "
              << secondsSince(t0) << " s\n";
    auto score = [&](const std::string& kind, int layers, int neurons, const PoseMetrics* cv_known) {
      GridRow row;
      row.grid = name;
      row.kind = kind;
      row.layers = layers;
      row.neurons = neurons;
      const auto o = studyMlp(options.baseline, layers, neurons);
      row.cv = cv_known ? *cv_known : crossValidate(*setup.layout, o, frames, options.folds, seed);
      LearnedModel model(*setup.layout, o);
      const auto t1 = Clock::now();
      model.train(frames);
      row.train_seconds = secondsSince(t1);
      const LearnedLocalizer localizer(*setup.layout, model);
      row.held_out = scoreFrames(held_out, [&](const Frame& f) { return localizer.localize(f); });
      return row;
    };
    rows.push_back(score("baseline", options.baseline.hidden_layers, options.baseline.neurons, nullptr));

    nlohmann::json trace = nlohmann::json::array();
    std::vector<PoseMetrics> trial_cv;
    t0 = Clock::now();
    const auto trials = bayesianOptimise(options.bo, [&](int layers, int neurons) {
      trial_cv.push_back(crossValidate(*setup.layout, studyMlp(options.baseline, layers, neurons), frames, options.folds, seed));
      trace.push_back({{"layers", layers}, {"neurons", neurons}, {"objective", trial_cv.back().objective()}});
      std::cerr << "  " << name << " trial " << trace.size() << ": " << layers << " x " << neurons << " -> "
                << trial_cv.back().objective() << "\n";
      return trial_cv.back().objective();
    });
    const double search_seconds = secondsSince(t0);
    if (trials.empty()) throw options::Error(config_path + ": bo: no trials (initial_points + iterations is 0)");
    const size_t best = static_cast<size_t>(std::min_element(trials.begin(), trials.end(), [](const auto& a, const auto& b) {
                                              return a.objective < b.objective;
                                            }) - trials.begin());
    GridRow optimised = score("optimised", trials[best].layers, trials[best].neurons, &trial_cv[best]);
    optimised.search_seconds = search_seconds;
    rows.push_back(optimised);
    if (g == 0) coarse_best = {trials[best].layers, trials[best].neurons};
    else rows.push_back(score("transferred from " + rows.front().grid, coarse_best.first, coarse_best.second, nullptr));
    traces.push_back({{"grid", name}, {"frames", frames.size()}, {"samples", markerSamples(frames)},
                      {"search_seconds", search_seconds}, {"trials", trace}});
  }

  std::cout << "### Per-grid search of the per-marker MLP (CV: 5-fold on the grid; held-out: " << held_out.size()
            << " frames off the grid, unseen image effects; MAE x / y mm / θ °)\n\n"
            << "| grid | row | shape | CV | held-out | held-out objective vs baseline | with pose | search s | train s |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json json_rows = nlohmann::json::array();
  double baseline_objective = 0.0;
  for (const auto& r : rows) {
    if (r.kind == "baseline") baseline_objective = r.held_out.metrics.objective();
    std::cout << "| " << r.grid << " | " << r.kind << " | " << r.layers << " × " << r.neurons << " | " << maeCell(r.cv)
              << " | " << maeCell(r.held_out.metrics) << " | "
              << (r.kind == "baseline" ? "–" : change(r.held_out.metrics.objective(), baseline_objective)) << " | "
              << fixed(100.0 * r.held_out.coverage, 1) << " % | " << (r.kind == "optimised" ? fixed(r.search_seconds, 0) : "–")
              << " | " << fixed(r.train_seconds, 1) << " |\n";
    json_rows.push_back({{"grid", r.grid}, {"row", r.kind}, {"layers", r.layers}, {"neurons", r.neurons},
                         {"cv", {{"x", toJson(r.cv.x)}, {"y", toJson(r.cv.y)}, {"yaw", toJson(r.cv.yaw)}, {"objective", r.cv.objective()}}},
                         {"held_out", toJson(r.held_out)}, {"search_seconds", r.search_seconds}, {"train_seconds", r.train_seconds}});
  }
  results["rows"] = json_rows;
  results["searches"] = traces;
  std::ofstream(out_dir + "/results.json") << results.dump(2) << '\n';
  return 0;
}

}  // namespace cairn::markers

int main(int argc, char** argv) {
  CLI::App app("bench-markers-grids: the per-grid search of the per-marker MLP, with baseline and transferred rows");
  std::string config = "bench/markers/grids.yaml", out = "build/bench-markers-grids", commit;
  app.add_option("--config", config, "bench options (YAML)");
  app.add_option("--out", out, "output folder for results.json");
  app.add_option("--commit", commit, "the commit the run is of, recorded in results.json");
  CLI11_PARSE(app, argc, argv);
  try {
    return cairn::markers::run(config, out, commit);
  } catch (const std::exception& e) {
    std::cerr << "bench-markers-grids: " << e.what() << "\n";
    return 2;
  }
}
