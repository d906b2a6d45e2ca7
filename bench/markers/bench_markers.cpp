// bench-markers: every marker localizer of the study on the same splits of the simulated
// RobotAtFactory field. Training: a pose grid over all headings (every heading_step_deg).
// Tuning split: a trajectory at headings and positions off the grid, where each learner's
// one knob is chosen. Reporting splits: another trajectory at the headings farthest from
// the grid's, with the training's image effects and with effects it never had. The
// classical learners (and the per-marker MLP) are also scored by 5-fold CV on the grid.
// Prints one Markdown table (every model, training time, model size, inference time) and
// the full metrics per split; writes results.json, the models and the grid's dataset.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include <CLI/CLI.hpp>

#include "bench_common.h"
#include "bench_options.h"
#include "core/angles.h"
#include "markers/setup.h"

namespace cairn::markers {
namespace {

struct Split {
  std::string name;
  std::vector<Frame> frames;
};

struct Row {
  std::string name, concept, learner, chosen = "–";
  std::optional<PoseMetrics> cv;
  std::vector<SplitScore> splits;  // tuning, then each reporting split
  double train_seconds = 0.0, tune_seconds = 0.0, cv_seconds = 0.0;
  long size_bytes = -1;
  double inference_seconds = 0.0;  // per frame, on the first reporting split
  nlohmann::json tuning_trials = nlohmann::json::array();
};

std::vector<double> headingsDeg(double offset, double step) {
  std::vector<double> out;
  for (double h = offset; h < offset + 360.0 - 1e-9; h += step) out.push_back(wrapAngle(degToRad(h)));
  return out;
}

void setKnob(const std::string& learner, double value, LearnedModelOptions* o) {
  const int n = static_cast<int>(std::lround(value));
  if (learner == "mlp") o->regressor.mlp.neurons = n;
  if (learner == "rf") o->regressor.rf.max_depth = n;
  if (learner == "svm") o->regressor.svm.gamma = value;
  if (learner == "knn") o->regressor.knn.k = n;
  if (learner == "gb") o->regressor.gb.max_depth = n;
  if (learner == "cnn") o->cnn.epochs = n;
}

LearnedModelOptions optionsOf(const BenchOptions& bench, const ModelEntry& entry) {
  LearnedModelOptions o = bench.learned;
  o.concept = entry.concept;
  if (entry.learner != "cnn") o.regressor.kind = entry.learner;
  o.per_marker = entry.per_marker;
  return o;
}

double tuningObjective(const SplitScore& s) {
  return s.coverage < 0.5 ? std::numeric_limits<double>::infinity() : s.metrics.objective();
}

nlohmann::json toJson(const Row& r, const std::vector<Split>& splits) {
  nlohmann::json j = {{"name", r.name}, {"concept", r.concept}, {"learner", r.learner}, {"chosen", r.chosen},
                      {"train_seconds", r.train_seconds}, {"tune_seconds", r.tune_seconds}, {"cv_seconds", r.cv_seconds},
                      {"size_bytes", r.size_bytes}, {"inference_seconds_per_frame", r.inference_seconds},
                      {"tuning_trials", r.tuning_trials}};
  if (r.cv) j["cv"] = {{"x", toJson(r.cv->x)}, {"y", toJson(r.cv->y)}, {"yaw", toJson(r.cv->yaw)}};
  for (size_t i = 0; i < r.splits.size(); ++i) j["splits"][splits[i].name] = toJson(r.splits[i]);
  return j;
}

void printTables(const std::vector<Row>& rows, const std::vector<Split>& splits, const Row& planar, std::ostream& out) {
  out << "| model | concept | learner | chosen | 5-fold CV on the grid | " << splits[0].name;
  for (size_t i = 1; i < splits.size(); ++i) out << " | " << splits[i].name << (i == 1 ? " | × planar" : "");
  out << " | with pose | train s | size kB | µs / frame |\n|---|---|---|---|---|---";
  for (size_t i = 1; i < splits.size(); ++i) out << (i == 1 ? "|---|---" : "|---");
  out << "|---|---|---|---|\n";
  const auto& ref = planar.splits[1].metrics;
  for (const auto& r : rows) {
    out << "| " << r.name << " | " << r.concept << " | " << r.learner << " | " << r.chosen << " | "
        << (r.cv ? maeCell(*r.cv) : "–");
    for (size_t i = 0; i < r.splits.size(); ++i) {
      out << " | " << maeCell(r.splits[i].metrics);
      if (i == 1) {
        const auto& m = r.splits[1].metrics;
        out << " | "
            << (m.x.n ? fixed((m.x.mae + m.y.mae) / (ref.x.mae + ref.y.mae), 1) + " / " + fixed(m.yaw.mae / ref.yaw.mae, 1)
                      : "–");
      }
    }
    out << " | " << fixed(100.0 * r.splits[1].coverage, 1) << " % | " << (r.learner == "–" ? "–" : fixed(r.train_seconds, 1))
        << " | " << (r.size_bytes < 0 ? "–" : fixed(static_cast<double>(r.size_bytes) / 1024.0, 1)) << " | "
        << fixed(r.inference_seconds * 1e6, 0) << " |\n";
  }
  for (size_t i = 0; i < splits.size(); ++i) {
    out << "\n#### " << splits[i].name << " (" << splits[i].frames.size() << " frames): every metric\n\n"
        << "| model | MAE x mm | MAE y mm | MAE θ ° | RMSE x mm | RMSE y mm | RMSE θ ° | NRMSE x | NRMSE y | NRMSE θ "
           "| R² x | R² y | R² θ | with pose |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      const auto& m = r.splits[i].metrics;
      out << "| " << r.name << " | " << fixed(m.x.mae * 1e3, 2) << " | " << fixed(m.y.mae * 1e3, 2) << " | "
          << fixed(radToDeg(m.yaw.mae), 2) << " | " << fixed(m.x.rmse * 1e3, 2) << " | " << fixed(m.y.rmse * 1e3, 2)
          << " | " << fixed(radToDeg(m.yaw.rmse), 2) << " | " << fixed(m.x.nrmse, 4) << " | " << fixed(m.y.nrmse, 4)
          << " | " << fixed(m.yaw.nrmse, 4) << " | " << fixed(m.x.r2, 4) << " | " << fixed(m.y.r2, 4) << " | "
          << fixed(m.yaw.r2, 4) << " | " << fixed(100.0 * r.splits[i].coverage, 1) << " % |\n";
    }
  }
}

}  // namespace

int run(const std::string& config_path, const std::string& out_dir, const std::string& commit) {
  const auto options = options::loadFile<BenchOptions>(config_path);
  if (options.reporting.empty()) throw options::Error(config_path + ": reporting: at least one split");
  const std::string setup_path = (std::filesystem::path(config_path).parent_path() / options.setup_file).string();
  const Setup setup = loadSetupFile(setup_path);
  const MarkerRenderer renderer(*setup.layout, *setup.camera, setup.render);
  const MarkerDetector detector(*setup.layout, *setup.camera);
  std::filesystem::create_directories(out_dir + "/models");
  const uint64_t seed = static_cast<uint64_t>(options.seed);
  const CnnOptions* thumbnails = &options.learned.cnn;
  nlohmann::json results = {{"config", config_path}, {"commit", commit}};

  GridSpec grid = options.region;
  grid.headings_rad = headingsDeg(0.0, options.heading_step_deg);
  auto t0 = Clock::now();
  const auto training = renderFrames(gridPoses(grid), renderer, detector, options.training_effects, seed, thumbnails);
  std::cerr << "training grid: " << training.size() << " frames, " << markerSamples(training) << " marker samples in "
            << secondsSince(t0) << " s\n";
  DatasetManifest manifest;
  manifest.name = "training_grid";
  manifest.seed = seed;
  manifest.grid = grid;
  manifest.effects = options.training_effects;
  manifest.field_file = setup_path;
  writeDataset(out_dir + "/datasets", manifest, training);
  results["training"] = {{"frames", training.size()}, {"samples", markerSamples(training)}, {"step_m", grid.step_m},
                         {"headings", grid.headings_rad.size()}};

  std::vector<Split> splits;
  std::vector<SplitOptions> split_options = {options.tuning};
  split_options.insert(split_options.end(), options.reporting.begin(), options.reporting.end());
  for (const auto& so : split_options) {
    const auto poses = trajectoryPoses(options.region, options.trajectory_frames,
                                       headingsDeg(so.heading_offset_deg, options.heading_step_deg), so.phase);
    const ImageEffects& effects = so.effects == "unseen" ? options.unseen_effects : options.training_effects;
    splits.push_back({so.name, renderFrames(poses, renderer, detector, effects, static_cast<uint64_t>(so.seed), thumbnails)});
    results["splits"].push_back({{"name", so.name}, {"frames", poses.size()}, {"heading_offset_deg", so.heading_offset_deg},
                                 {"phase", so.phase}, {"effects", so.effects}, {"seed", so.seed}});
  }
  // What the CNN pays beyond its network: shrinking a full frame.
  const cv::Mat full = renderer.render(splits[1].frames.front().truth, options.training_effects, 1);
  t0 = Clock::now();
  for (int i = 0; i < 20; ++i) cnnThumbnail(full, options.learned.cnn);
  const double thumbnail_seconds = secondsSince(t0) / 20.0;

  std::vector<Row> rows;
  auto scoreSplits = [&](Row* row, const std::function<LocalizationResult(const Frame&)>& localize) {
    for (const auto& split : splits) row->splits.push_back(scoreFrames(split.frames, localize));
    row->inference_seconds = row->splits[1].seconds_per_frame;
  };
  for (const std::string method : {"fused", "pnp", "planar"}) {
    AnalyticalOptions a;
    a.method = method;
    const AnalyticalLocalizer localizer(*setup.layout, *setup.camera, a);
    Row row;
    row.name = method;
    row.concept = "analytical";
    row.learner = "–";
    scoreSplits(&row, [&](const Frame& f) { return localizer.localize(f.detection.markers); });
    rows.push_back(row);
    std::cerr << method << " scored\n";
  }
  const Row planar = rows.back();

  for (const auto& entry : options.models) {
    Row row;
    row.name = entry.name;
    row.concept = entry.concept;
    row.learner = entry.learner;
    LearnedModelOptions chosen = optionsOf(options, entry);
    t0 = Clock::now();
    double best = std::numeric_limits<double>::infinity(), best_value = 0.0;
    for (double value : entry.tune) {
      LearnedModelOptions o = chosen;
      setKnob(entry.learner, value, &o);
      LearnedModel model(*setup.layout, o);
      model.train(training);
      const LearnedLocalizer localizer(*setup.layout, model);
      const SplitScore s = scoreFrames(splits[0].frames, [&](const Frame& f) { return localizer.localize(f); });
      row.tuning_trials.push_back({{"value", value}, {"objective", s.metrics.objective()}, {"coverage", s.coverage}});
      std::cerr << "  " << entry.name << " knob " << value << ": tuning objective " << s.metrics.objective() << "\n";
      if (row.tuning_trials.size() == 1 || tuningObjective(s) < best) {
        best = tuningObjective(s);
        best_value = value;
      }
    }
    if (!entry.tune.empty()) {
      setKnob(entry.learner, best_value, &chosen);
      row.chosen = fixed(best_value, best_value == std::floor(best_value) ? 0 : 3);
    }
    row.tune_seconds = secondsSince(t0);
    if (entry.cross_validate) {
      t0 = Clock::now();
      row.cv = crossValidate(*setup.layout, chosen, training, options.folds, seed);
      row.cv_seconds = secondsSince(t0);
    }
    LearnedModel model(*setup.layout, chosen);
    t0 = Clock::now();
    model.train(training);
    row.train_seconds = secondsSince(t0);
    std::string file = entry.name;
    std::replace(file.begin(), file.end(), ' ', '_');
    const std::string path = out_dir + "/models/" + file + ".yml.gz";
    model.save(path);
    row.size_bytes = static_cast<long>(std::filesystem::file_size(path));
    const LearnedLocalizer localizer(*setup.layout, model);
    scoreSplits(&row, [&](const Frame& f) { return localizer.localize(f); });
    if (entry.concept == "image") row.inference_seconds += thumbnail_seconds;
    std::cerr << entry.name << ": trained in " << row.train_seconds << " s (tuning " << row.tune_seconds << " s, CV "
              << row.cv_seconds << " s)\n";
    rows.push_back(row);
  }

  std::cout << "### Every model on the same splits (MAE x / y mm / θ °; training grid " << training.size()
            << " frames over " << grid.headings_rad.size() << " headings)\n\n";
  printTables(rows, splits, planar, std::cout);
  for (const auto& r : rows) results["models"].push_back(toJson(r, splits));
  results["thumbnail_seconds"] = thumbnail_seconds;
  std::ofstream(out_dir + "/results.json") << results.dump(2) << '\n';
  return 0;
}

}  // namespace cairn::markers

int main(int argc, char** argv) {
  CLI::App app("bench-markers: every marker localizer of the study on the same held-out splits");
  std::string config = "bench/markers/bench.yaml", out = "build/bench-markers", commit;
  app.add_option("--config", config, "bench options (YAML)");
  app.add_option("--out", out, "output folder for results.json, the models and the training grid's dataset");
  app.add_option("--commit", commit, "the commit the run is of, recorded in results.json");
  CLI11_PARSE(app, argc, argv);
  try {
    return cairn::markers::run(config, out, commit);
  } catch (const std::exception& e) {
    std::cerr << "bench-markers: " << e.what() << "\n";
    return 2;
  }
}
