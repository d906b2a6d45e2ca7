// Metrics, Bayesian optimisation, datasets and the learned models on tiny grids: the
// features of both concepts, training, the localizer, and model files.

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "markers/bayes_opt.h"
#include "markers/dataset.h"
#include "markers/metrics.h"
#include "markers/learned_model.h"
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
  const int samples = markerSamples(a);
  REQUIRE(samples > 0);
  REQUIRE(samples == markerSamples(b));
  for (size_t f = 0; f < a.size(); ++f) {
    REQUIRE(a[f].detection.markers.size() == b[f].detection.markers.size());
    for (size_t i = 0; i < a[f].detection.markers.size(); ++i) {
      CHECK(a[f].detection.markers[i].tvec_camera_marker_m == b[f].detection.markers[i].tvec_camera_marker_m);
    }
  }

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
  CHECK(text.find("samples: " + std::to_string(samples)) != std::string::npos);
  CHECK(text.find("seed: 11") != std::string::npos);
  std::filesystem::remove_all(dir);
}

namespace {

struct Rig {
  Setup setup = loadSetupFile("configs/markers/setup.yaml");
  MarkerRenderer renderer{*setup.layout, *setup.camera, setup.render};
  MarkerDetector detector{*setup.layout, *setup.camera};
  const FieldLayout& layout() const { return *setup.layout; }
  std::vector<Frame> frames(double step, std::vector<double> headings, uint64_t seed, const CnnOptions* thumbnail = nullptr) {
    GridSpec grid;
    grid.x_min_m = 0.6, grid.x_max_m = 0.7, grid.y_min_m = 0.5, grid.y_max_m = 0.6, grid.step_m = step;
    grid.headings_rad = std::move(headings);
    return renderFrames(gridPoses(grid), renderer, detector, ImageEffects{}, seed, thumbnail);
  }
};

std::string tempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_learned_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace

TEST_CASE("concept 1: one row per frame, a slot per layout marker, markers not seen masked to zero") {
  Rig rig;
  const Frame frame = rig.frames(0.1, {0.5}, 3).front();
  LearnedModelOptions options;
  options.concept = "frame";
  options.regressor.mlp.budget_madds = 1e7;
  LearnedModel model(rig.layout(), options);
  const int slots = static_cast<int>(rig.layout().markers().size());
  const cv::Mat row = model.features(frame.detection.markers);
  REQUIRE(row.rows == 1);
  REQUIRE(row.cols == slots * 15);
  int seen = 0;
  for (const auto& d : frame.detection.markers) {
    if (!d.known || !d.pose_valid) continue;
    const int slot = rig.layout().indexOf(d.id);
    ++seen;
    CHECK(row.at<float>(0, slot * 15) == 1.0f);
    CHECK(row.at<float>(0, slot * 15 + 1) == d.corners_px[0].x);
    CHECK(row.at<float>(0, slot * 15 + 14) == static_cast<float>(d.tvec_camera_marker_m[2]));
  }
  REQUIRE(seen >= 2);
  REQUIRE(seen < slots);
  int present = 0;
  for (int m = 0; m < slots; ++m) present += row.at<float>(0, m * 15) == 1.0f ? 1 : 0;
  CHECK(present == seen);
  // Every column but a flag is masked by its slot's flag.
  const auto& masks = model.maskColumns();
  CHECK(masks[0] == -1);
  CHECK(masks[1] == 0);
  CHECK(masks[15 + 14] == 15);

  // After training, a slot that is not seen scales to exactly zero; a seen one does not.
  model.train(rig.frames(0.02, {0.5, 2.0}, 4));
  const cv::Mat scaled = model.scaleInputs(row);
  for (int m = 0; m < slots; ++m) {
    if (row.at<float>(0, m * 15) != 0.0f) continue;
    for (int k = 1; k < 15; ++k) CHECK(scaled.at<float>(0, m * 15 + k) == 0.0f);
  }
  CHECK(model.features({}).empty());
}

TEST_CASE("per-marker features: the study's one-hot id and pose, or the marker's kind, pose and corners") {
  Rig rig;
  const Frame frame = rig.frames(0.1, {0.5}, 3).front();
  LearnedModelOptions options;
  LearnedModel study(rig.layout(), options);
  std::vector<const MarkerSpec*> specs;
  const cv::Mat rows = study.features(frame.detection.markers, &specs);
  REQUIRE(rows.rows >= 2);
  REQUIRE(static_cast<int>(specs.size()) == rows.rows);
  const int ids = static_cast<int>(rig.layout().markers().size());
  CHECK(rows.cols == ids + 6);
  CHECK(rows.at<float>(0, rig.layout().indexOf(specs[0]->id)) == 1.0f);
  CHECK(cv::sum(rows.row(0).colRange(0, ids))[0] == 1.0);
  options.per_marker = {"kind", true, "marker"};
  const cv::Mat kind_rows = LearnedModel(rig.layout(), options).features(frame.detection.markers);
  CHECK(kind_rows.cols == 2 + 6 + 8);
  CHECK(kind_rows.rows == rows.rows);
}

TEST_CASE("learned models localize from markers better than the grid's centre, in both target frames") {
  Rig rig;
  const auto frames = rig.frames(0.02, {0.5}, 5);
  // Predicting the grid's centre would give an x MAE of about 0.025 m.
  for (const std::string target : {"field", "marker"}) {
    INFO(target);
    LearnedModelOptions options;
    options.per_marker = {target == "field" ? "one_hot" : "kind", target == "marker", target};
    options.regressor.mlp = {1, 16, 500, 4e7};
    double coverage = 0.0;
    const PoseMetrics cv = crossValidate(rig.layout(), options, frames, 5, 1, &coverage);
    CHECK(coverage > 0.9);
    CHECK(cv.x.mae < 0.015);
    CHECK(cv.y.mae < 0.015);
  }
  LearnedModelOptions options;
  options.regressor.kind = "knn";
  LearnedModel model(rig.layout(), options);
  model.train(frames);
  const LearnedLocalizer localizer(rig.layout(), model);
  CHECK(localizer.name() == "knn per-marker");
  const Pose2 truth(0.65, 0.55, 0.5);
  const auto result = localizer.localize(rig.detector.detect(rig.renderer.render(truth, ImageEffects{}, 99)).markers);
  REQUIRE(result.ok());
  CHECK((result.T_field_base.translation() - truth.translation()).norm() < 0.03);
  CHECK(localizer.localize(std::vector<MarkerDetection>{}).status == LocalizationStatus::kNoMarkers);
}

TEST_CASE("a model file loads by path with the same predictions, and wrong layouts and broken files are refused") {
  Rig rig;
  CnnOptions cnn;
  cnn.input_width = 32, cnn.input_height = 24, cnn.channels = {4, 4}, cnn.hidden = 8, cnn.epochs = 2;
  const auto frames = rig.frames(0.05, {0.5, 2.0}, 6, &cnn);
  for (const std::string concept : {"per_marker", "frame", "image"}) {
    INFO(concept);
    LearnedModelOptions options;
    options.concept = concept;
    options.regressor.kind = "rf";
    options.regressor.rf.trees = 5;
    options.cnn = cnn;
    LearnedModel model(rig.layout(), options);
    model.train(frames);
    const std::string path = tempFile(concept + ".yml.gz");
    model.save(path);
    const LearnedModel loaded = LearnedModel::load(path, rig.layout());
    CHECK(loaded.learner() == (concept == "image" ? "cnn" : "rf"));
    const LearnedLocalizer a(rig.layout(), model), b(rig.layout(), loaded);
    const auto ra = a.localize(frames[3]), rb = b.localize(frames[3]);
    REQUIRE(ra.ok());
    REQUIRE(rb.ok());
    CHECK((ra.T_field_base.translation() - rb.T_field_base.translation()).norm() < 1e-9);
    if (concept == "image") CHECK(model.trainingLosses().size() == 2);

    FieldLayoutOptions fewer = rig.layout().options();
    fewer.markers.pop_back();
    const FieldLayout other(fewer);
    CHECK_THROWS_WITH(LearnedModel::load(path, other), Catch::Contains("another field layout"));
    std::filesystem::remove(path);
  }
  const std::string broken = tempFile("broken.yml");
  std::ofstream(broken) << "%YAML:1.0\nformat: something-else\n";
  CHECK_THROWS_WITH(LearnedModel::load(broken, rig.layout()), Catch::Contains("not a cairn-marker-model-1 file"));
  std::ofstream(broken) << "not yaml at all: [";
  CHECK_THROWS(LearnedModel::load(broken, rig.layout()));
  CHECK_THROWS_WITH(LearnedModel::load(tempFile("missing.yml"), rig.layout()), Catch::Contains("cannot read"));
  std::filesystem::remove(broken);
}

}  // namespace cairn::markers
