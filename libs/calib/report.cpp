#include "calib/report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "calib/svg_plot.h"

namespace cairn::calib {
namespace {

nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json toJson(const TruthMetrics& m) {
  if (!m.available) return nullptr;
  return {{"ate_rmse_m", m.ate_rmse_m},
          {"ate_heading_rmse_deg", m.ate_heading_rmse_deg},
          {"relations", m.relations},
          {"relation_translation_rmse_m", m.relation_translation_rmse_m},
          {"relation_heading_rmse_deg", m.relation_heading_rmse_deg}};
}

nlohmann::json candidateFitJson(const CandidateScore& s) {
  nlohmann::json parameters = nlohmann::json::object(), stddev = nlohmann::json::object();
  for (size_t i = 0; i < s.parameter_names.size() && i < s.parameters.size(); ++i) {
    parameters[s.parameter_names[i]] = s.parameters[i];
    stddev[s.parameter_names[i]] = i < s.stddev.size() ? finite(s.stddev[i]) : nlohmann::json(nullptr);
  }
  return {{"model_parameters", parameters}, {"model_stddev", stddev}};
}

nlohmann::json toJson(const SelectionRound& round) {
  nlohmann::json scores = nlohmann::json::array();
  for (const auto& s : round.scores) {
    scores.push_back({{"effect", s.name},
                      {"delta_bic", finite(s.delta_bic)},
                      {"fit_z", finite(s.fit_z)},
                      {"heldout_improvement", s.heldout_improvement},
                      {"heldout_z", s.heldout_z},
                      {"heldout_windows", s.heldout_windows},
                      {"heldout_translation_change",
                       std::isfinite(s.heldout_translation_change) ? nlohmann::json(s.heldout_translation_change) : nlohmann::json(nullptr)},
                      {"heldout_heading_change",
                       std::isfinite(s.heldout_heading_change) ? nlohmann::json(s.heldout_heading_change) : nlohmann::json(nullptr)},
                      {"accepted", s.accepted},
                      {"verdict", s.verdict},
                      {"fit", candidateFitJson(s)}});
  }
  return {{"model", round.model}, {"candidates", scores}, {"chosen", round.chosen}};
}

nlohmann::json droppedJson(const std::vector<DroppedEffect>& dropped) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : dropped) {
    out.push_back({{"name", d.name},
                   {"delta_bic", finite(d.score.delta_bic)},
                   {"heldout_improvement", d.score.heldout_improvement},
                   {"heldout_z", d.score.heldout_z},
                   {"heldout_translation_change", finite(d.score.heldout_translation_change)},
                   {"heldout_heading_change", finite(d.score.heldout_heading_change)},
                   {"reason", d.verdict}});
  }
  return out;
}

nlohmann::json lacksJson(const std::vector<Lack>& lacks) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& l : lacks) {
    out.push_back({{"residual", l.relation.residual}, {"cause", l.relation.cause}, {"r2", l.relation.r2},
                   {"slope", l.relation.slope}, {"t", l.t}, {"windows", l.relation.count},
                   {"closest_effect", l.closest_effect}, {"r2_with_closest", l.r2_with_closest}, {"text", l.text}});
  }
  return out;
}

bool calibratorOnly(const EffectEstimate& e) {
  for (const auto& p : e.patch) {
    if (p.file != kCalibratorOnly) return false;
  }
  return true;
}

// How a scale between SLAM and the wheels was told apart (or not) from its look-alikes.
std::string scaleNote(const CalibrationResult& r) {
  const bool range = r.final_model.has("range_scale"), wheels = r.final_model.has("wheel_radii"),
             track = r.final_model.has("track_width");
  if (!range && !wheels) return "";
  std::string note =
      "A range scale scales SLAM's translations but not its turns; a common scale of both wheel radii scales the "
      "wheels' translations and turns alike; the track width scales the turns alone. ";
  if (range && wheels && track) {
    note += "All three are in the model, where they share one degree of freedom (a common wheel scale s is a range "
            "scale s with the track width s times wider): the wheels keep their declared mean radius and the common "
            "scale is reported as the range scale.";
  } else if (range && track) {
    note += "Here SLAM's translations were scaled and the turns needed the track width: this is also what a common "
            "wheel scale with a track width scaled by as much would give, which the log cannot tell apart; the "
            "selection kept the explanation with fewer parameters.";
  } else if (range) {
    note += "Here the translations were scaled and the turns were not: a range scale, not the wheels.";
  } else {
    note += "Here the wheels' translations and turns were scaled together: the wheels, not the ranges.";
  }
  return note + "\n";
}

nlohmann::json relationsJson(const std::vector<CauseRelation>& relations) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : relations) {
    out.push_back({{"residual", r.residual}, {"cause", r.cause}, {"slope", r.slope}, {"r2", r.r2}, {"n", r.count}});
  }
  return out;
}

// Patch entries grouped by file, later entries of the same key winning.
std::map<std::string, std::map<std::string, std::vector<double>>> patchByFile(const std::vector<EffectEstimate>& effects) {
  std::map<std::string, std::map<std::string, std::vector<double>>> out;
  for (const auto& e : effects) {
    for (const auto& p : e.patch) out[p.file][p.key] = p.value;
  }
  return out;
}

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

std::string figuresRow(const std::string& name, const ErrorFigures& f) {
  return "| " + name + " | " + std::to_string(f.windows) + " | " + fmt("%.4f", f.translation_rmse_m) + " | " +
         fmt("%.2f", f.translation_per_path_percent) + " | " + fmt("%.3f", f.heading_rmse_deg) + " | " +
         fmt("%.3f", f.gyro_heading_rmse_deg) + " |\n";
}

std::string truthRow(const std::string& name, const TruthMetrics& m) {
  return "| " + name + " | " + fmt("%.4f", m.ate_rmse_m) + " | " + fmt("%.3f", m.ate_heading_rmse_deg) + " | " +
         fmt("%.4f", m.relation_translation_rmse_m) + " | " + fmt("%.3f", m.relation_heading_rmse_deg) + " |\n";
}

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

void addScanFigures(nlohmann::json* figures, const ScanResidualFigures& s) {
  (*figures)["scan_residual_rms_m"] = s.rms_m;
  (*figures)["scan_residual_mean_abs_m"] = s.mean_abs_m;
  (*figures)["scan_residual_matched_fraction"] = s.matchedFraction();
  (*figures)["scan_residual_beams"] = s.beams;
}

nlohmann::json scanJson(const ScanResidualFigures& s) {
  return {{"scans", s.scans}, {"beams", s.beams}, {"matched", s.matched}, {"rms_m", s.rms_m},
          {"mean_abs_m", s.mean_abs_m}};
}

std::string scanRow(const std::string& name, const ScanResidualFigures& s) {
  return "| " + name + " | " + std::to_string(s.scans) + " | " + std::to_string(s.beams) + " | " +
         fmt("%.1f", 100.0 * s.matchedFraction()) + " | " + fmt("%.4f", s.rms_m) + " | " + fmt("%.4f", s.mean_abs_m) +
         " |\n";
}

nlohmann::json effectsJson(const std::vector<EffectEstimate>& estimates) {
  nlohmann::json effects = nlohmann::json::array();
  for (const auto& e : estimates) {
    nlohmann::json parameters = nlohmann::json::object(), stddev = nlohmann::json::object(),
                   raw = nlohmann::json::object(), raw_stddev = nlohmann::json::object();
    for (size_t i = 0; i < e.reported.size(); ++i) {
      parameters[e.reported[i].name] = e.reported[i].value;
      stddev[e.reported[i].name] = finite(e.reported_stddev[i]);
    }
    for (size_t i = 0; i < e.parameters.size(); ++i) {
      raw[e.parameter_names[i]] = e.parameters[i];
      raw_stddev[e.parameter_names[i]] = finite(e.stddev[i]);
    }
    effects.push_back({{"name", e.name},
                       {"description", e.description},
                       {"parameters", parameters},
                       {"stddev", stddev},
                       {"model_parameters", raw},
                       {"model_stddev", raw_stddev}});
  }
  return effects;
}

}  // namespace

nlohmann::json toJson(const LoopReport& report) {
  const CalibrationResult& r = report.final;
  const nlohmann::json effects = effectsJson(r.effects);
  nlohmann::json before = nlohmann::json(r.before.asMap()), after = nlohmann::json(r.after.asMap());
  if (!report.iterations.empty()) {
    // Scan-to-map: the reference of the first pass (SLAM with the declared model) and of
    // the last (SLAM with the fitted one).
    addScanFigures(&before, report.iterations.front().scan_residuals);
    addScanFigures(&after, report.iterations.back().scan_residuals_fitted);
  }
  nlohmann::json iterations = nlohmann::json::array();
  for (const auto& it : report.iterations) {
    nlohmann::json rounds = nlohmann::json::array();
    for (const auto& round : it.rounds) rounds.push_back(toJson(round));
    iterations.push_back({{"index", it.index},
                          {"reference_poses", it.reference_poses},
                          {"effects", effectsJson(it.effects)},
                          {"yaw_rate_lag_s", it.lag.valid ? nlohmann::json(it.lag.lag_s) : nlohmann::json(nullptr)},
                          {"selection", rounds},
                          {"dropped", droppedJson(it.dropped)},
                          {"scan_residuals", scanJson(it.scan_residuals)},
                          {"scan_residuals_fitted", scanJson(it.scan_residuals_fitted)},
                          {"slam_vs_ground_truth", toJson(it.slam_truth)}});
  }
  nlohmann::json patch = nlohmann::json::object();
  for (const auto& [file, keys] : patchByFile(r.effects)) {
    for (const auto& [key, value] : keys) patch[file][key] = value.size() == 1 ? nlohmann::json(value[0]) : nlohmann::json(value);
  }
  nlohmann::json not_patched = nlohmann::json::array();
  for (const auto& e : r.effects) {
    if (calibratorOnly(e)) {
      not_patched.push_back({{"effect", e.name},
                             {"reason", std::string("no process of the stack applies it (in the patch's ") +
                                            kCalibratorOnly + " section for cairn-calibrate --apply)"}});
    }
  }
  nlohmann::json slam = nlohmann::json::object();
  if (!report.iterations.empty()) {
    slam["before"] = toJson(report.declared_slam_truth);
    slam["after"] = toJson(report.iterations.back().slam_truth);
  }
  nlohmann::json sweep_profile = nullptr;
  if (report.sweep_profile) {
    const CandidateScore& s = report.sweep_profile->score;
    nlohmann::json trials = nlohmann::json::array();
    for (const auto& t : report.sweep_profile->trials) {
      auto blocks = [](const std::map<long, double>& b) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& [k, v] : b) out.push_back({k, v});
        return out;
      };
      trials.push_back({{"sweep_s", t.sweep_s},
                        {"fit_cost_m2", t.fit_cost_m2},
                        {"heldout_cost_m2", t.heldout_cost_m2},
                        {"fit_mean_log_ratio", t.fit_score},
                        {"fit_blocks", blocks(t.fit_blocks)},
                        {"heldout_blocks", blocks(t.heldout_blocks)}});
    }
    sweep_profile = {{"trials", trials},
                     {"sweep_s", s.parameters.empty() ? 0.0 : s.parameters[0]},
                     {"stddev_s", s.stddev.empty() || !std::isfinite(s.stddev[0]) ? nlohmann::json(nullptr)
                                                                                   : nlohmann::json(s.stddev[0])},
                     {"fit_z", s.fit_z},
                     {"heldout_improvement", s.heldout_improvement},
                     {"heldout_z", s.heldout_z},
                     {"heldout_blocks", s.heldout_windows},
                     {"accepted", s.accepted},
                     {"verdict", s.verdict}};
  }
  return {{"log", report.log_path},
          {"config", report.config_dir},
          {"declared",
           {{"wheel_radius_left_m", report.declared.odometry.wheel_radius_left_m},
            {"wheel_radius_right_m", report.declared.odometry.wheel_radius_right_m},
            {"track_width_m", report.declared.odometry.track_width_m},
            {"ticks_per_revolution", report.declared.odometry.ticks_per_revolution},
            {"lidar_mount_xyyaw", {report.declared.T_base_laser.x(), report.declared.T_base_laser.y(),
                                   report.declared.T_base_laser.yaw()}}}},
          {"effects", effects},
          {"dropped_effects", droppedJson(r.dropped)},
          {"model_still_lacks", lacksJson(r.lacks)},
          {"scale_note", scaleNote(r)},
          {"significant_effects_remaining", !report.converged},
          {"reference_given", report.reference_given},
          {"loop_stopped", report.stop_reason},
          {"before", before},
          {"after", after},
          {"heldout",
           {{"fit_windows", r.num_fit_windows},
            {"test_windows", r.num_test_windows},
            {"note", "errors over windows of fixed path length in the held-out part of the log, against the final SLAM "
                     "reference; 'before' is the declared model, 'after' the model fitted on the other part; "
                     "scan_residual_*: per-beam distances of the held-out part's scans to the map of the other scans, "
                     "at the first pass's SLAM poses (before) and the last pass's (after)"}}},
          {"slam_vs_ground_truth", slam},
          {"config_patch", patch},
          {"not_patched", not_patched},
          {"diagnosis", {{"before", relationsJson(r.relations_before)}, {"after", relationsJson(r.relations_after)}}},
          {"iterations", iterations},
          {"sweep_profile", sweep_profile},
          {"fit_summary", r.fit_summary}};
}

std::string configPatchYaml(const std::vector<EffectEstimate>& effects) {
  std::ostringstream out;
  out << "# Corrections found by cairn-calibrate, by config file and the dotted keys its process reads:\n"
         "# drivers/base.yaml (cairn-base-driver), drivers/lidar.yaml (cairn-lidar-driver) and fusion.yaml\n"
         "# (cairn-fusion) under configs/; mapper.yaml is the --config directory's (cairn-mapper).\n";
  const auto by_file = patchByFile(effects);
  if (by_file.empty()) out << "{}\n";
  for (const auto& [file, keys] : by_file) {
    if (file == kCalibratorOnly) {
      out << "# Effects no process of the stack applies; cairn-calibrate --apply reads them (a slip box is in the\n"
             "# map frame of the calibrated log, which starts at its first pose).\n";
    }
    out << file << ":\n";
    for (const auto& [key, value] : keys) {
      out << "  " << key << ": ";
      if (value.size() == 1) {
        out << fmt("%.9g", value[0]);
      } else {
        out << "[";
        for (size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << fmt("%.9g", value[i]);
        out << "]";
      }
      out << "\n";
    }
  }
  return out.str();
}

std::string toMarkdown(const LoopReport& report) {
  const CalibrationResult& r = report.final;
  std::ostringstream md;
  md << "# Calibration report\n\nLog: `" << report.log_path << "`, declared configs: `" << report.config_dir << "`.\n\n";
  md << "## Effects found\n\n";
  if (r.effects.empty() && r.lacks.empty()) md << "No significant effect: the declared model explains the data.\n\n";
  if (r.effects.empty() && !r.lacks.empty()) {
    md << "No effect of the library passed the selection, but the declared model does not explain the data (see "
          "\"What the model still lacks\").\n\n";
  }
  for (const auto& e : r.effects) {
    md << "- **" << e.name << "**: " << e.description << ".";
    for (size_t i = 0; i < e.reported.size(); ++i) {
      md << " " << e.reported[i].name << " = " << fmt("%.6g", e.reported[i].value);
      if (std::isfinite(e.reported_stddev[i])) md << " ± " << fmt("%.2g", e.reported_stddev[i]);
      md << (i + 1 < e.reported.size() ? ";" : "");
    }
    md << "\n";
  }
  for (const auto& d : r.dropped) {
    md << "- ~~" << d.name << "~~: taken by the forward selection, then " << d.verdict << "; not in the model or the "
       << "patch.\n";
  }
  const std::string note = scaleNote(r);
  if (!note.empty()) md << "\n" << note;
  md << "\n## What the model still lacks\n\n";
  if (r.lacks.empty()) {
    md << "Nothing the diagnosis can see: no residual component follows a candidate cause (R² >= 0.2 at 5 standard "
          "errors) after the last pass.\n";
  }
  for (const auto& l : r.lacks) md << "- " << l.text << ".\n";
  if (report.reference_given) {
    md << "\nOne pass against the given reference trajectory (`--reference`): SLAM was not rerun with the fitted "
          "model, so the loop has not confirmed the effects.\n";
  } else if (report.converged) {
    md << "\nThe last pass found what the pass before found: no further significant effect remains.\n";
  } else if (report.stop_reason == "oscillating") {
    md << "\nThe loop did not settle: rerunning SLAM with the effect made it vanish, and without it made it return. "
          "The last pass's effects are reported; treat them as unconfirmed.\n";
  } else {
    md << "\nThe loop stopped at its pass limit before it settled.\n";
  }
  md << "\n## Held-out odometry prediction error\n\nFitted on " << r.num_fit_windows
     << " windows of the first part of the log; scored on windows of fixed path length in the rest, against the "
        "final SLAM reference.\n\n";
  md << "| model | windows | translation RMSE (m) | translation / path (%) | heading RMSE (deg) | gyro heading RMSE "
        "(deg) |\n|---|---|---|---|---|---|\n";
  md << figuresRow("declared (before)", r.before) << figuresRow("calibrated (after)", r.after);
  if (!report.iterations.empty()) {
    md << "\n## Scan-to-map residuals\n\nEvery " << "queried beam of the held-out part's scans against the map of "
          "the other scans (scans within one time bucket left out), at the SLAM poses of a pass; the residual is the "
          "distance to the line through the map points around the endpoint.\n\n| SLAM pass | scans | beams | matched (%) "
          "| RMS (m) | mean abs (m) |\n|---|---|---|---|---|---|\n";
    md << scanRow("first (declared model)", report.iterations.front().scan_residuals)
       << scanRow("last (calibrated model)", report.iterations.back().scan_residuals_fitted);
  }
  if (!report.iterations.empty() && report.declared_slam_truth.available) {
    md << "\n## SLAM against ground truth\n\n| SLAM run | ATE RMSE (m) | ATE heading (deg) | relation RMSE (m) | "
          "relation heading (deg) |\n|---|---|---|---|---|\n";
    md << truthRow("declared model, scans as stamped", report.declared_slam_truth)
       << truthRow("calibrated model", report.iterations.back().slam_truth);
  }
  md << "\n## Passes of the loop\n\n";
  for (const auto& it : report.iterations) {
    md << "Pass " << it.index << " (" << it.reference_poses << " reference poses, yaw-rate lag "
       << (it.lag.valid ? fmt("%.4f s", it.lag.lag_s) : std::string("n/a")) << "):";
    for (const auto& round : it.rounds) {
      md << "\n- with {";
      for (size_t i = 0; i < round.model.size(); ++i) md << (i ? ", " : "") << round.model[i];
      md << "}:";
      for (const auto& s : round.scores) {
        md << " " << s.name << (std::isnan(s.delta_bic) ? " fit z " + fmt("%.1f", s.fit_z) : " ΔBIC " + fmt("%.1f", s.delta_bic))
           << " held-out " << fmt("%+.1f%%", -100.0 * s.heldout_improvement) << " (z " << fmt("%.1f", s.heldout_z)
           << ")" << (s.accepted ? " ✓" : "");
        if (!s.accepted && (s.delta_bic < 0 || s.fit_z > 0)) md << " (" << s.verdict << ")";
        md << ";";
      }
      md << " → " << (round.chosen.empty() ? std::string("nothing significant") : "add " + round.chosen);
    }
    md << "\n\n";
  }
  if (report.sweep_profile) {
    const auto& p = *report.sweep_profile;
    md << "## Lidar sweep, profiled with SLAM re-run on de-swept scans\n\n| sweep (ms) | fitting part's cost "
          "(m²) | held-out part's cost (m²) | fitting blocks' mean log ratio to no sweep |\n|---|---|---|---|\n";
    for (const auto& t : p.trials) {
      md << "| " << fmt("%.1f", 1e3 * t.sweep_s) << " | " << fmt("%.4f", t.fit_cost_m2) << " | "
         << fmt("%.4f", t.heldout_cost_m2) << " | " << fmt("%.3f", t.fit_score) << " |\n";
    }
    md << "\n" << (p.score.accepted ? "Taken: " : "Not taken: ") << fmt("%.1f ms", 1e3 * p.score.parameters[0])
       << " (" << p.score.verdict << "; fitting part z " << fmt("%.1f", p.score.fit_z) << ", held-out "
       << fmt("%+.1f%%", -100.0 * p.score.heldout_improvement) << ", z " << fmt("%.1f", p.score.heldout_z) << ").\n\n";
  }
  md << "## Strongest residual–cause relations (R², before → after)\n\n| residual | cause | R² before | R² after |\n"
        "|---|---|---|---|\n";
  std::vector<size_t> order(r.relations_before.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return r.relations_before[a].r2 > r.relations_before[b].r2; });
  for (size_t k = 0; k < std::min<size_t>(8, order.size()); ++k) {
    const auto& b = r.relations_before[order[k]];
    const double after = order[k] < r.relations_after.size() ? r.relations_after[order[k]].r2 : 0.0;
    md << "| " << b.residual << " | " << b.cause << " | " << fmt("%.3f", b.r2) << " | " << fmt("%.3f", after) << " |\n";
  }
  md << "\nPlots: `residuals_forward_m.svg`, `residuals_lateral_m.svg`, `residuals_heading_rad.svg`, "
        "`residuals_gyro_rad.svg` (red before, blue after).\n\n## Config patch\n\n```yaml\n"
     << configPatchYaml(r.effects) << "```\n";
  for (const auto& e : r.effects) {
    if (calibratorOnly(e)) {
      md << "\n" << e.name << " is reported, not patched: no process of the stack applies it (cairn-calibrate --apply "
         << "does).\n";
    }
  }
  return md.str();
}

void writeReport(const LoopReport& report, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path out(dir);
  writeFile(out / "report.json", toJson(report).dump(2) + "\n");
  writeFile(out / "report.md", toMarkdown(report));
  writeFile(out / "config_patch.yaml", configPatchYaml(report.final.effects));
  const CalibrationResult& r = report.final;
  for (int c = 0; c < kNumComponents; ++c) {
    std::vector<ScatterPanel> panels;
    for (const std::string& cause : causeNames()) {
      ScatterPanel p;
      p.title = cause;
      p.y_label = componentName(c);
      for (size_t i = 0; i < r.windows.size(); ++i) {
        if (c == kGyro && !r.residuals_before[i].has_gyro) continue;
        p.x.push_back(causeValue(r.windows[i], cause));
        p.y_before.push_back(residualValue(r.residuals_before[i], c));
        p.y_after.push_back(residualValue(r.residuals_after[i], c));
      }
      panels.push_back(std::move(p));
    }
    writeFile(out / (std::string("residuals_") + componentName(c) + ".svg"),
              renderScatterSvg(std::string("window residual ") + componentName(c) + " against its candidate causes",
                               panels));
  }
}

}  // namespace cairn::calib
