#include "calib/transfer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calib/report.h"
#include "calib/selection.h"

namespace cairn::calib {
namespace {

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

nlohmann::json figuresJson(const TransferFigures& f) {
  return {{"all", f.all.asMap()}, {"first_half", f.first_half.asMap()}, {"second_half", f.second_half.asMap()}};
}

nlohmann::json effectsJson(const std::vector<EffectEstimate>& effects) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : effects) {
    nlohmann::json parameters = nlohmann::json::object(), stddev = nlohmann::json::object();
    for (size_t i = 0; i < e.parameters.size(); ++i) {
      parameters[e.parameter_names[i]] = e.parameters[i];
      stddev[e.parameter_names[i]] = std::isfinite(e.stddev[i]) ? nlohmann::json(e.stddev[i]) : nlohmann::json(nullptr);
    }
    out.push_back({{"name", e.name}, {"model_parameters", parameters}, {"model_stddev", stddev}});
  }
  return out;
}

nlohmann::json scanJson(const ScanResidualFigures& s) {
  return {{"scans", s.scans}, {"beams", s.beams}, {"matched", s.matched}, {"rms_m", s.rms_m}};
}

std::string row(const std::string& name, const ErrorFigures& f) {
  return "| " + name + " | " + std::to_string(f.windows) + " | " + fmt("%.4f", f.translation_rmse_m) + " | " +
         fmt("%.3f", f.heading_rmse_deg) + " |\n";
}

}  // namespace

TransferFigures transferFigures(const ModelState& model, const PreparedData& data, const DeclaredModel& declared,
                                const WindowOptions& options) {
  TransferFigures out;
  if (data.reference.size() < 2) return out;
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), declared.odometry.track_width_m,
                            &data.gyro);
  const std::vector<Window> windows = observedWindows(data, options, WindowKind::kPathLength);
  const double split = 0.5 * (data.reference.front().t_s + data.reference.back().t_s);
  std::vector<Window> first, second;
  for (const Window& w : windows) (w.t1_s <= split ? first : second).push_back(w);
  out.all = errorFigures(model, predictor, windows);
  out.first_half = errorFigures(model, predictor, first);
  out.second_half = errorFigures(model, predictor, second);
  return out;
}

std::vector<EffectEstimate> describeModel(const ModelState& model, const std::vector<Eigen::MatrixXd>& covariance) {
  std::vector<EffectEstimate> out;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    out.push_back(describeEffect(*model.effects[k], model.parameters[k],
                                 k < covariance.size() ? covariance[k] : Eigen::MatrixXd()));
  }
  return out;
}

std::vector<EffectEstimate> refitPatch(const ModelState& model, const PreparedData& data, const DeclaredModel& declared,
                                       const WindowOptions& options) {
  ModelState odometry;
  for (size_t k = 0; k < model.effects.size(); ++k) {
    if (model.effects[k]->scanOnly()) continue;
    odometry.effects.push_back(model.effects[k]);
    odometry.parameters.push_back(model.parameters[k]);
  }
  if (odometry.effects.empty() || data.reference.size() < 2) return {};
  const Predictor predictor(data.wheels, positionsAt(data.reference, data.wheels), declared.odometry.track_width_m,
                            &data.gyro);
  const std::vector<Window> windows = observedWindows(data, options, WindowKind::kDuration);
  const FitResult fit = fitOrKeep(odometry, predictor, windows);
  return describeModel(fit.model, fit.covariance);
}

nlohmann::json toJson(const TransferReport& r) {
  nlohmann::json truth = nullptr;
  if (r.ground_truth) {
    truth = {{"declared", figuresJson(r.declared_on_truth)}, {"patched", figuresJson(r.patched_on_truth)}};
  }
  nlohmann::json slam_truth = nlohmann::json::object();
  if (r.slam_declared_truth.available) {
    slam_truth["declared"] = {{"ate_rmse_m", r.slam_declared_truth.ate_rmse_m},
                              {"ate_heading_rmse_deg", r.slam_declared_truth.ate_heading_rmse_deg}};
    slam_truth["patched"] = {{"ate_rmse_m", r.slam_patched_truth.ate_rmse_m},
                             {"ate_heading_rmse_deg", r.slam_patched_truth.ate_heading_rmse_deg}};
  }
  return {{"log", r.log_path},
          {"config", r.config_dir},
          {"patch", r.patch_path},
          {"patch_effects", effectsJson(r.patch)},
          {"ignored_patch_entries", r.ignored},
          {"refitted_here", effectsJson(r.refitted)},
          {"against_patched_slam", {{"before", figuresJson(r.declared_on_patched)}, {"after", figuresJson(r.patched_on_patched)}}},
          {"against_declared_slam",
           {{"before", figuresJson(r.declared_on_declared)}, {"after", figuresJson(r.patched_on_declared)}}},
          {"odometry_against_ground_truth", truth},
          {"scan_to_map", {{"declared", scanJson(r.scans_declared)}, {"patched", scanJson(r.scans_patched)}}},
          {"slam_vs_ground_truth", slam_truth},
          {"note", "before = the declared model, after = the patched one; odometry errors over windows of fixed path "
                   "length (nothing is fitted on this log, so every window is held out); odometry_against_ground_truth "
                   "uses the wheel effects only (radii, track width)"}};
}

std::string toMarkdown(const TransferReport& r) {
  std::ostringstream md;
  md << "# A calibration patch on another log\n\nLog: `" << r.log_path << "`, declared configs: `" << r.config_dir
     << "`, patch: `" << r.patch_path << "`.\n\n## The patch, and its effects refitted on this log\n\n";
  if (r.patch.empty()) md << "The patch holds no effect.\n";
  for (const auto& e : r.patch) {
    md << "- **" << e.name << "**:";
    for (size_t i = 0; i < e.parameters.size(); ++i) md << " " << e.parameter_names[i] << " = " << fmt("%.6g", e.parameters[i]);
    for (const auto& f : r.refitted) {
      if (f.name != e.name) continue;
      md << "; refitted here:";
      for (size_t i = 0; i < f.parameters.size(); ++i) {
        md << " " << fmt("%.6g", f.parameters[i]) << (std::isfinite(f.stddev[i]) ? " ± " + fmt("%.2g", f.stddev[i]) : "");
      }
    }
    md << "\n";
  }
  for (const auto& key : r.ignored) md << "- `" << key << "`: no effect reads it; ignored.\n";
  md << "\n## Odometry prediction error (before = declared, after = patched)\n\n| model, reference | windows | "
        "translation RMSE (m) | heading RMSE (deg) |\n|---|---|---|---|\n";
  md << row("declared, patched SLAM", r.declared_on_patched.all) << row("patched, patched SLAM", r.patched_on_patched.all)
     << row("declared, declared SLAM", r.declared_on_declared.all)
     << row("patched, declared SLAM", r.patched_on_declared.all);
  if (r.ground_truth) {
    md << row("declared wheels, ground truth", r.declared_on_truth.all)
       << row("patched wheels, ground truth", r.patched_on_truth.all);
  }
  md << "\n## Scan-to-map residuals\n\n| SLAM run | beams | matched (%) | RMS (m) |\n|---|---|---|---|\n";
  md << "| declared | " << r.scans_declared.beams << " | " << fmt("%.1f", 100.0 * r.scans_declared.matchedFraction())
     << " | " << fmt("%.4f", r.scans_declared.rms_m) << " |\n| patched | " << r.scans_patched.beams << " | "
     << fmt("%.1f", 100.0 * r.scans_patched.matchedFraction()) << " | " << fmt("%.4f", r.scans_patched.rms_m) << " |\n";
  return md.str();
}

void writeTransferReport(const TransferReport& report, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream json(std::filesystem::path(dir) / "apply_report.json");
  json << toJson(report).dump(2) << "\n";
  std::ofstream md(std::filesystem::path(dir) / "apply_report.md");
  md << toMarkdown(report);
  if (!json || !md) throw std::runtime_error(dir + ": cannot write the apply report");
}

}  // namespace cairn::calib
