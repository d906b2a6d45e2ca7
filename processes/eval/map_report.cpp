#include "map_report.h"

#include <cmath>
#include <cstdio>

namespace cairn::evaltool {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

nlohmann::json toJson(const eval::AngleStats& s) {
  return {{"count", s.count}, {"mean_deg", s.mean_deg}, {"rms_deg", s.rms_deg}, {"max_deg", s.max_deg}};
}

nlohmann::json toJson(const eval::WallQuality& q) {
  nlohmann::json doubled = nlohmann::json::array();
  for (const auto& p : q.doubled) {
    doubled.push_back({{"x_m", p.middle.x()}, {"y_m", p.middle.y()}, {"separation_m", p.separation_m},
                       {"overlap_m", p.overlap_m}, {"angle_deg", p.angle_deg}});
  }
  return {{"occupied_cells", q.occupied_cells}, {"walls", q.walls}, {"wall_cells", q.wall_cells},
          {"wall_cell_share", q.wallCellShare()}, {"wall_length_m", q.wall_length_m},
          {"straightness_rms_m", q.straightness_rms_m}, {"parallelism", toJson(q.parallelism)},
          {"doubled_pairs", q.doubled_pairs}, {"blurred_cells", q.blurred_cells}, {"blurred_share", q.blurredShare()},
          {"doubled", doubled}};
}

nlohmann::json toJson(const eval::OccupancyMatch& m) {
  return {{"tolerance_m", m.tolerance_m}, {"precision", m.precision()}, {"recall", m.recall()},
          {"observed_recall", m.observedRecall()}, {"f1", m.f1()}, {"mean_error_m", m.mean_error_m},
          {"map_occupied", m.map_occupied}, {"map_matched", m.map_matched}, {"truth_occupied", m.truth_occupied},
          {"truth_matched", m.truth_matched}, {"truth_observed", m.truth_observed},
          {"truth_observed_matched", m.truth_observed_matched}};
}

nlohmann::json gridJson(const core::GridMap& g) {
  return {{"width", g.width}, {"height", g.height}, {"resolution_m", g.resolution_m}, {"origin_m", {g.origin_x_m, g.origin_y_m}}};
}

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, a, b, c, d);
  return buffer;
}

std::string row(const char* name, const std::string& map, const std::string& truth) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "  %-30s %16s %16s\n", name, map.c_str(), truth.c_str());
  return buffer;
}

std::string parallelism(const eval::AngleStats& s) {
  return s.count ? format("%.2f / %.2f (%g)", s.mean_deg, s.max_deg, static_cast<double>(s.count)) : "-";
}

}  // namespace

nlohmann::json toJson(const MapReportHeader& h, const eval::MapQualityOptions& o, const eval::MapQuality& q) {
  nlohmann::json json = {
      {"map", h.map_path},
      {"map_grid", gridJson(h.map)},
      {"options",
       {{"tolerance_cells", o.tolerance_cells}, {"min_wall_m", o.walls.min_length_m}, {"wall_band_cells", o.walls.band_cells},
        {"max_gap_cells", o.walls.max_gap_cells}, {"max_angle_deg", o.pairs.max_angle_deg},
        {"min_blur_cells", o.pairs.min_blur_cells}, {"max_blur_m", o.pairs.max_blur_m},
        {"max_opposite_m", o.pairs.max_opposite_m}}},
      {"walls", toJson(q.map)}};
  if (!h.truth) return json;
  json["ground_truth"] = h.truth_source;
  json["truth_grid"] = gridJson(*h.truth);
  json["T_gt_map"] = {h.T_gt_map.x(), h.T_gt_map.y(), h.T_gt_map.yaw()};
  json["truth_walls"] = toJson(*q.truth);
  json["occupancy"] = toJson(*q.match);
  json["slope_error"] = {{"walls", toJson(q.slope->error)}, {"matched_length_m", q.slope->matched_length_m},
                         {"wall_length_m", q.slope->wall_length_m}, {"matched_share", q.slope->matchedShare()}};
  return json;
}

std::string toText(const MapReportHeader& h, const eval::MapQuality& q) {
  std::string out = h.map_path + format(" (%g x %g cells at %.3f m)", h.map.width, h.map.height, h.map.resolution_m) + "\n";
  if (h.truth) {
    out += "  against " + h.truth_source +
           format(" (%g x %g cells at %.3f m)", h.truth->width, h.truth->height, h.truth->resolution_m) +
           format(", map frame at (%.3f, %.3f, %.2f deg)\n", h.T_gt_map.x(), h.T_gt_map.y(), h.T_gt_map.yaw() * kDegPerRad);
    const auto& m = *q.match;
    out += format("  occupied cells within %.3f m: precision %.4f, recall %.4f, observed recall %.4f,", m.tolerance_m,
                  m.precision(), m.recall(), m.observedRecall()) +
           format(" F1 %.4f, mean error %.4f m\n", m.f1(), m.mean_error_m);
    const auto& s = *q.slope;
    out += s.error.count ? format("  wall slope error: rms %.3f deg, max %.3f deg over %g walls (%.1f%% of the wall length)\n",
                                  s.error.rms_deg, s.error.max_deg, static_cast<double>(s.error.count), 100 * s.matchedShare())
                         : "  wall slope error: no wall of the map lies on a wall of the truth\n";
  }
  const eval::WallQuality none;
  const eval::WallQuality& t = q.truth ? *q.truth : none;
  const bool with_truth = q.truth.has_value();
  const auto cell = [&](const char* fmt, double map_value, double truth_value) {
    return std::make_pair(format(fmt, map_value), with_truth ? format(fmt, truth_value) : std::string());
  };
  out += row("", "map", with_truth ? "ground truth" : "");
  const auto add = [&](const char* name, const std::pair<std::string, std::string>& values) {
    out += row(name, values.first, values.second);
  };
  add("walls", cell("%g", static_cast<double>(q.map.walls), static_cast<double>(t.walls)));
  add("wall length (m)", cell("%.1f", q.map.wall_length_m, t.wall_length_m));
  add("occupied cells on walls (%)", cell("%.1f", 100 * q.map.wallCellShare(), 100 * t.wallCellShare()));
  add("straightness rms (m)", cell("%.4f", q.map.straightness_rms_m, t.straightness_rms_m));
  add("parallelism mean/max deg (n)", {parallelism(q.map.parallelism), with_truth ? parallelism(t.parallelism) : ""});
  add("doubled wall pairs", cell("%g", static_cast<double>(q.map.doubled_pairs), static_cast<double>(t.doubled_pairs)));
  add("blurred wall cells (%)", cell("%.2f", 100 * q.map.blurredShare(), 100 * t.blurredShare()));
  return out;
}

}  // namespace cairn::evaltool
