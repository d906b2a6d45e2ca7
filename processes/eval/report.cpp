#include "report.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/time.h"

namespace cairn::evaltool {
namespace {

std::string line(const char* name, const eval::ErrorStats& s, const char* unit) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "  %-14s %10.6f ± %10.6f %-5s (max %.6f)\n", name, s.mean, s.std, unit, s.max);
  return buffer;
}

}  // namespace

void checkFinite(const nlohmann::json& json) {
  if (json.is_structured()) {
    for (const auto& item : json) checkFinite(item);
  } else if (json.is_number_float() && !std::isfinite(json.get<double>())) {
    throw std::runtime_error("the metric is not finite");
  }
}

nlohmann::json toJson(const eval::ErrorStats& stats) {
  return {{"mean", stats.mean}, {"std", stats.std}, {"max", stats.max}, {"count", stats.count}};
}

nlohmann::json toJson(const eval::LookupOptions& lookup) {
  return {{"mode", eval::lookupName(lookup.mode)}, {"tolerance_s", utimeToSeconds(lookup.tolerance_us)}};
}

nlohmann::json toJson(const eval::RelationsResult& r) {
  return {{"used", r.used},
          {"missing", r.missing},
          {"translation_m", toJson(r.translation_m)},
          {"translation_sq_m2", toJson(r.translation_sq_m2)},
          {"rotation_deg", toJson(r.rotation_deg)},
          {"rotation_sq_deg2", toJson(r.rotation_sq_deg2)}};
}

nlohmann::json toJson(const eval::AteResult& r) {
  return {{"used", r.used},
          {"missing", r.missing},
          {"rmse_m", r.rmse_m},
          {"rmse_rot_deg", r.rmse_rot_deg},
          {"translation_m", toJson(r.translation_m)},
          {"T_gt_est", {r.T_gt_est.x(), r.T_gt_est.y(), r.T_gt_est.yaw()}}};
}

std::string toText(const eval::RelationsResult& r) {
  std::string out = "  relations used " + std::to_string(r.used) + ", missing " + std::to_string(r.missing) + "\n";
  out += line("translation", r.translation_m, "m");
  out += line("translation^2", r.translation_sq_m2, "m^2");
  out += line("rotation", r.rotation_deg, "deg");
  out += line("rotation^2", r.rotation_sq_deg2, "deg^2");
  return out;
}

std::string toText(const eval::AteResult& r) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "  poses used %zu, missing %zu\n  ATE rmse %.6f m, heading rmse %.4f deg\n",
                r.used, r.missing, r.rmse_m, r.rmse_rot_deg);
  return buffer + line("translation", r.translation_m, "m");
}

}  // namespace cairn::evaltool
