#pragma once

// What the page may ask for, parsed from its JSON text messages.

#include <optional>
#include <string>
#include <variant>

namespace cairn::dashboard {

struct GoalRequest {
  double x_m, y_m;
};
struct InitialPoseRequest {
  double x_m, y_m, yaw_rad;
};
struct SheriffRequest {
  std::string command;  // "start|stop|restart NAME|GROUP|all"
};
using BrowserRequest = std::variant<GoalRequest, InitialPoseRequest, SheriffRequest>;

// nullopt (with *error set) for anything malformed or unknown. Whether the sender may
// act is the session's (web::Incoming::authorized), not the message's.
std::optional<BrowserRequest> parseBrowserRequest(const std::string& text, std::string* error);

}  // namespace cairn::dashboard
