// Metrics, Bayesian optimisation, datasets and the learned localizer on tiny grids.

#include <cmath>
#include <filesystem>
#include <fstream>

#include "markers/bayes_opt.h"
#include "markers/dataset.h"
#include "markers/metrics.h"
#include "markers/mlp_localizer.h"
#include "markers/setup.h"
#include "testing/catch.h"

namespace cairn::markers {

TEST_CASE("regression metrics match hand-computed values, angles wrap") {
  const auto m = regressionMetrics({0.0, 1.0, 2.0, 3.0}, {0.5, 1.0, 2.0, 2.5});
  CHECK(m.mae == Approx(0.25));
  CHECK(m.rmse == Approx(std::sqrt(0.125)));
  CHECK(m.nrmse == Approx(std::sqrt(0.125) / 3.0));
  CHECK(m.r2 == Approx(1.0 - 0.5 / 5.0));
  const auto a = regressionMetrics({3.1, -3.1}, {-3.1, 3.1}, true);
  CHECK(a.mae == Approx(2.0 * M_PI - 6.2).margin(1e-9));
}

TEST_CASE("Bayesian optimisation finds the minimum of a smooth function of layers and neurons") {
  BayesOptOptions options;
  options.seed = 3;
  int calls = 0;
  const auto trials = bayesianOptimise(options, [&](int layers, int neurons) {
    ++calls;
    return 0.01 + std::pow(layers - 4, 2) * 0.01 + std::pow(std::log(double(neurons) / 100.0), 2) * 0.05;
  });
  CHECK(calls == 30);
  REQUIRE(trials.size() == 30);
  CHECK(trials[9].initial);
  CHECK(!trials[10].initial);
  double best_initial = 1e9, best = 1e9;
  for (const auto& t : trials) {
    if (t.initial) best_initial = std::min(best_initial, t.objective);
    best = std::min(best, t.objective);
  }
  CHECK(best < best_initial);
  CHECK(best < 0.02);
  // The same seed gives the same trials.
  const auto again = bayesianOptimise(options, [&](int layers, int neurons) {
    return 0.01 + std::pow(layers - 4, 2) * 0.01 + std::pow(std::log(double(neurons) / 100.0), 2) * 0.05;
  });
  for (size_t i = 0; i < trials.size(); ++i) CHECK((again[i].layers == trials[i].layers && again[i].neurons == trials[i].neurons));
}

TEST_CASE("a grid dataset is reproducible from its seed and written with a manifest") {
  const Setup setup = loadSetupFile("configs/markers/setup.yaml");
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  GridSpec grid;
  grid.x_min_m = 0.6, grid.x_max_m = 0.62, grid.y_min_m = 0.5, grid.y_max_m = 0.52, grid.step_m = 0.01;
  grid.headings_rad = {0.0, 3.0};
  const auto poses = gridPoses(grid);
  REQUIRE(poses.size() == 18);
  ImageEffects effects;
  effects.noise_sigma = 3.0;
  const auto a = renderFrames(poses, renderer, detector, effects, 11);
  const auto b = renderFrames(poses, renderer, detector, effects, 11);
  const auto sa = samplesFrom(a), sb = samplesFrom(b);
  REQUIRE(!sa.empty());
  REQUIRE(sa.size() == sb.size());
  for (size_t i = 0; i < sa.size(); ++i) CHECK(sa[i].tvec == sb[i].tvec);

  const std::string dir = (std::filesystem::temp_directory_path() / "cairn_markers_dataset_test").string();
  DatasetManifest manifest;
  manifest.name = "tiny";
  manifest.seed = 11;
  manifest.grid = grid;
  manifest.effects = effects;
  manifest.field_file = "configs/markers/field.yaml";
  writeDataset(dir, manifest, a);
  std::ifstream in(dir + "/tiny.manifest.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("samples: " + std::to_string(sa.size())) != std::string::npos);
  CHECK(text.find("seed: 11") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the MLP learns the pose from per-marker samples better than predicting the mean") {
  const Setup setup = loadSetupFile("configs/markers/setup.yaml");
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  GridSpec grid;
  grid.x_min_m = 0.6, grid.x_max_m = 0.7, grid.y_min_m = 0.5, grid.y_max_m = 0.6, grid.step_m = 0.02;
  grid.headings_rad = {0.5};
  const auto samples = samplesFrom(renderFrames(gridPoses(grid), renderer, detector, ImageEffects{}, 5));
  REQUIRE(samples.size() > 50);
  MlpOptions options;
  options.hidden_layers = 1;
  options.neurons = 16;
  options.budget_madds = 4e7;
  const PoseMetrics cv = crossValidate(*setup.layout, options, samples, 5, 1);
  // Predicting the grid's centre would give an x MAE of about 0.025 m.
  CHECK(cv.x.n == static_cast<int>(samples.size()));
  CHECK(cv.x.mae < 0.015);
  CHECK(cv.y.mae < 0.015);
  CHECK(cv.x.r2 > 0.3);

  MlpModel model(*setup.layout, options);
  model.train(samples);
  const MlpLocalizer localizer(*setup.layout, model);
  const Pose2 truth(0.65, 0.55, 0.5);
  const auto result = localizer.localize(detector.detect(renderer.render(truth, ImageEffects{}, 99)).markers);
  REQUIRE(result.ok());
  CHECK((result.T_field_base.translation() - truth.translation()).norm() < 0.03);
}

}  // namespace cairn::markers
