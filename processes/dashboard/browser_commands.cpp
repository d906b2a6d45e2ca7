#include "browser_commands.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace cairn::dashboard {
namespace {

bool finiteNumber(const nlohmann::json& j, const char* key, double* out) {
  if (!j.contains(key) || !j[key].is_number()) return false;
  *out = j[key].get<double>();
  return std::isfinite(*out);
}

}  // namespace

std::optional<BrowserRequest> parseBrowserRequest(const std::string& text, std::string* error) {
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    *error = "not a JSON object with a type";
    return std::nullopt;
  }
  const std::string type = j["type"];
  double x = 0, y = 0, yaw = 0;
  if (type == "goal") {
    if (finiteNumber(j, "x_m", &x) && finiteNumber(j, "y_m", &y)) return GoalRequest{x, y};
  } else if (type == "initial_pose") {
    if (finiteNumber(j, "x_m", &x) && finiteNumber(j, "y_m", &y) && finiteNumber(j, "yaw_rad", &yaw)) {
      return InitialPoseRequest{x, y, yaw};
    }
  } else if (type == "sheriff") {
    if (j.contains("command") && j["command"].is_string()) {
      const std::string command = j["command"];
      const auto verb = command.substr(0, command.find(' '));
      if ((verb == "start" || verb == "stop" || verb == "restart") && command.size() < 200) return SheriffRequest{command};
    }
  } else {
    *error = "unknown request type '" + type + "'";
    return std::nullopt;
  }
  *error = "bad fields for '" + type + "'";
  return std::nullopt;
}

}  // namespace cairn::dashboard
