#include "browser_commands.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace cairn::dashboard {
namespace {

bool finiteNumber(const nlohmann::json& j, const char* key, double* out) {
  if (!j.contains(key) || !j[key].is_number()) return false;
  *out = j[key].get<double>();
  return std::isfinite(*out);
}

bool shortString(const nlohmann::json& j, const char* key, size_t max_size, std::string* out) {
  if (!j.contains(key) || !j[key].is_string()) return false;
  *out = j[key].get<std::string>();
  return !out->empty() && out->size() <= max_size;
}

std::optional<BrowserRequest> parseFields(const std::string& type, const nlohmann::json& j) {
  double x = 0, y = 0, yaw = 0;
  std::string a, b;
  if (type == "goal") {
    if (!finiteNumber(j, "x_m", &x) || !finiteNumber(j, "y_m", &y)) return std::nullopt;
    if (!j.contains("yaw_rad")) return GoalRequest{x, y, std::nullopt};
    if (finiteNumber(j, "yaw_rad", &yaw)) return GoalRequest{x, y, yaw};
  } else if (type == "initial_pose") {
    if (finiteNumber(j, "x_m", &x) && finiteNumber(j, "y_m", &y) && finiteNumber(j, "yaw_rad", &yaw)) {
      return InitialPoseRequest{x, y, yaw};
    }
  } else if (type == "sheriff") {
    if (shortString(j, "command", 200, &a)) {
      const auto verb = a.substr(0, a.find(' '));
      if (verb == "start" || verb == "stop" || verb == "restart") return SheriffRequest{a};
    }
  } else if (type == "teleop") {
    if (finiteNumber(j, "forward", &x) && finiteNumber(j, "turn", &y) && std::abs(x) <= 1.0 && std::abs(y) <= 1.0) {
      return TeleopRequest{x, y};
    }
  } else if (type == "plot_add" || type == "plot_remove") {
    if (shortString(j, "channel", 200, &a) && shortString(j, "path", 200, &b)) return PlotRequest{type == "plot_add", a, b};
  } else if (type == "fields") {
    if (shortString(j, "channel", 200, &a)) return FieldsRequest{a};
  } else if (type == "logs") {
    return LogsRequest{};
  } else if (type == "playback_open") {
    if (shortString(j, "path", 4096, &a)) return PlaybackOpenRequest{a};
  } else if (type == "playback") {
    if (shortString(j, "action", 16, &a)) {
      if (a == "play" || a == "pause" || a == "close") return PlaybackControlRequest{a, 0.0};
      if ((a == "seek" || a == "speed") && finiteNumber(j, "value", &x)) return PlaybackControlRequest{a, x};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<BrowserRequest> parseBrowserRequest(const std::string& text, std::string* error) {
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    *error = "not a JSON object with a type";
    return std::nullopt;
  }
  const std::string type = j["type"];
  static const char* known[] = {"goal", "initial_pose", "sheriff", "teleop", "plot_add", "plot_remove",
                                "fields", "logs", "playback_open", "playback"};
  if (std::find(std::begin(known), std::end(known), type) == std::end(known)) {
    *error = "unknown request type '" + type + "'";
    return std::nullopt;
  }
  auto request = parseFields(type, j);
  if (!request) *error = "bad fields for '" + type + "'";
  return request;
}

bool isAction(const BrowserRequest& request) {
  return std::holds_alternative<GoalRequest>(request) || std::holds_alternative<InitialPoseRequest>(request) ||
         std::holds_alternative<SheriffRequest>(request) || std::holds_alternative<TeleopRequest>(request) ||
         std::holds_alternative<LogsRequest>(request) || std::holds_alternative<PlaybackOpenRequest>(request);
}

}  // namespace cairn::dashboard
