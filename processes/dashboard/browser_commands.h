#pragma once

// What the page may ask for, parsed from its JSON text messages.

#include <optional>
#include <string>
#include <variant>

namespace cairn::dashboard {

struct GoalRequest {
  double x_m, y_m;
  std::optional<double> yaw_rad;  // a drag from the goal gives its heading
};
struct InitialPoseRequest {
  double x_m, y_m, yaw_rad;
};
struct SheriffRequest {
  std::string command;  // "start|stop|restart NAME|GROUP|all"
};
// Manual driving: fractions of the configured limits, each in [-1, 1].
struct TeleopRequest {
  double forward, turn;
};
struct PlotRequest {
  bool add;
  std::string channel, path;
};
struct FieldsRequest {
  std::string channel;
};
struct LogsRequest {};
struct PlaybackOpenRequest {
  std::string path;
};
struct PlaybackControlRequest {
  std::string action;  // play, pause, seek (value: seconds from the start), speed (value), close
  double value = 0.0;
};
using BrowserRequest = std::variant<GoalRequest, InitialPoseRequest, SheriffRequest, TeleopRequest, PlotRequest,
                                    FieldsRequest, LogsRequest, PlaybackOpenRequest, PlaybackControlRequest>;

// nullopt (with *error set) for anything malformed or unknown. Whether the sender may
// act is the session's (web::Incoming::authorized), not the message's.
std::optional<BrowserRequest> parseBrowserRequest(const std::string& text, std::string* error);

// True for the requests that act on the robot or the machine (they need the token and
// the live view): goals, poses, process buttons, driving, opening logs.
bool isAction(const BrowserRequest& request);

}  // namespace cairn::dashboard
