#include "dashboard_node.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "browser_commands.h"
#include "bus/msg_conversion.h"
#include "cairn/goal_t.hpp"
#include "cairn/pm_sheriff_command_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "dashboard_access.h"
#include "dashboard_view.h"
#include "playback.h"
#include "session_frames.h"
#include "static_assets.h"
#include "web/web_server.h"

namespace cairn::dashboard {
namespace {

using Clock = std::chrono::steady_clock;

double wallSeconds() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

// A view's frames go to the pages in its room.
class RoomSink : public FrameSink {
 public:
  RoomSink(web::WebServer& server, std::string room, std::string mode)
      : server_(server), room_(std::move(room)), mode_(std::move(mode)) {}
  void sticky(const std::string& key, const std::string& frame) override {
    server_.setSticky(key, frame, room_);
    server_.broadcast(frame, room_);
  }
  void sendTo(uint64_t session, const std::string& frame) override { server_.sendTo(session, frame); }
  void reset() override {
    server_.clearRoom(room_);
    server_.broadcast(resetFrame(mode_), room_);
  }
  const std::string& room() const { return room_; }

 private:
  web::WebServer& server_;
  std::string room_, mode_;
};

// A log played back for one page, in a room of its own.
struct PlaybackRoom {
  PlaybackRoom(web::WebServer& server, uint64_t session, const std::string& path, const DashboardOptions& options)
      : sink(server, "log:" + std::to_string(session), "playback"),
        plots(static_cast<size_t>(options.max_plot_series)),
        playback(path, sink, plots, options) {}
  RoomSink sink;
  PlotSampler plots;
  Playback playback;
  double last_state_s = 0.0;
};

struct Session {
  bool authorized = false;
  std::unique_ptr<PlaybackRoom> playback;
  bool driving = false;  // its last teleop was not a stop
  Clock::time_point last_teleop{};
};

struct State {
  explicit State(const web::WebServerOptions& web, const DashboardOptions& o)
      : options(o), server(web), live_sink(server, "", "live"), live_plots(static_cast<size_t>(o.max_plot_series)) {}
  DashboardOptions options;
  web::WebServer server;
  RoomSink live_sink;
  PlotSampler live_plots;
  FrameAlignment live_alignment;
  std::unique_ptr<DashboardView> live;
  std::map<uint64_t, Session> sessions;
  long bad_requests = 0;
  long refused = 0;
  long teleop_stops = 0;  // stops the server sent for pages that went silent while driving

  void notice(uint64_t session, const std::string& level, const std::string& text) {
    server.sendTo(session, noticeFrame(level, text));
  }
};

void publishTeleop(bus::Runtime& rt, const State& state, double forward, double turn) {
  cairn::twist_command_t msg{};
  msg.utime = rt.now();
  msg.vx_mps = forward * state.options.teleop.max_speed_mps;
  msg.yaw_rate_radps = turn * state.options.teleop.max_yaw_rate_radps;
  rt.bus().publish(state.options.teleop.channel, msg);
}

void closePlayback(State& state, uint64_t id, Session& session) {
  if (!session.playback) return;
  state.server.clearRoom(session.playback->sink.room());
  session.playback.reset();
  state.server.sendTo(id, resetFrame("live"));
  state.server.joinRoom(id, "");
}

void openPlayback(State& state, uint64_t id, Session& session, const std::string& path) {
  int open = 0;
  for (const auto& [other, s] : state.sessions) open += s.playback ? 1 : 0;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return state.notice(id, "error", "playback: no such log file: " + path);
  if (!session.playback && open >= state.options.playback.max_sessions) {
    return state.notice(id, "error", "playback: " + std::to_string(open) + " logs are open already (playback.max_sessions)");
  }
  closePlayback(state, id, session);
  state.live_plots.removeSession(id);
  session.playback = std::make_unique<PlaybackRoom>(state.server, id, path, state.options);
  state.server.sendTo(id, resetFrame("playback"));
  state.server.joinRoom(id, session.playback->sink.room());
  spdlog::info("dashboard: session {} plays back {}", id, path);
}

void handlePlot(State& state, uint64_t id, Session& session, const PlotRequest& plot) {
  PlotSampler& plots = session.playback ? session.playback->plots : state.live_plots;
  const SeriesKey key{plot.channel, plot.path};
  if (!plot.add) return plots.remove(id, key);
  const std::string type = session.playback ? session.playback->playback.typeOf(plot.channel) : state.live->typeOf(plot.channel);
  std::string error;
  if (!plots.add(id, key, type, &error)) state.notice(id, "error", "plot " + plot.channel + "." + plot.path + ": " + error);
}

void handleFields(State& state, uint64_t id, const Session& session, const FieldsRequest& request) {
  const std::string type = session.playback ? session.playback->playback.typeOf(request.channel) : state.live->typeOf(request.channel);
  const bus::LcmStruct* schema = type.empty() ? nullptr : bus::LcmSchemas::cairn().byName(type);
  state.server.sendTo(id, fieldsFrame(request.channel, type, schema ? numericFields(*schema) : FieldList{}));
}

void handlePlayback(State& state, uint64_t id, Session& session, const PlaybackControlRequest& request) {
  if (request.action == "close") return closePlayback(state, id, session);
  if (!session.playback) return state.notice(id, "error", "playback: no log is open");
  Playback& playback = session.playback->playback;
  if (request.action == "play") playback.play();
  if (request.action == "pause") playback.pause();
  if (request.action == "seek") playback.seek(request.value);
  if (request.action == "speed") playback.setSpeed(request.value);
  session.playback->last_state_s = 0.0;  // the page sees the change at once
}

void act(bus::Runtime& rt, State& state, uint64_t id, Session& session, const BrowserRequest& request) {
  if (const auto* goal = std::get_if<GoalRequest>(&request)) {
    cairn::goal_t msg{};
    msg.utime = rt.now();
    msg.frame_id = "map";
    msg.x_m = goal->x_m;
    msg.y_m = goal->y_m;
    msg.has_yaw = goal->yaw_rad.has_value();
    msg.yaw_rad = goal->yaw_rad.value_or(0.0);
    msg.tolerance_m = state.options.goal_tolerance_m;
    rt.bus().publish("GOAL", msg);
  } else if (const auto* pose = std::get_if<InitialPoseRequest>(&request)) {
    rt.bus().publish("INITIAL_POSE", bus::toStampedMsg(rt.now(), "map", "base_link", Pose2(pose->x_m, pose->y_m, pose->yaw_rad)));
  } else if (const auto* sheriff = std::get_if<SheriffRequest>(&request)) {
    cairn::pm_sheriff_command_t msg;
    msg.utime = rt.now();
    msg.origin = "dashboard";
    msg.command = sheriff->command;
    rt.bus().publish("PM_SHERIFF_COMMAND", msg);
  } else if (const auto* teleop = std::get_if<TeleopRequest>(&request)) {
    publishTeleop(rt, state, teleop->forward, teleop->turn);
    session.driving = teleop->forward != 0.0 || teleop->turn != 0.0;
    session.last_teleop = Clock::now();
  } else if (std::holds_alternative<LogsRequest>(request)) {
    state.server.sendTo(id, logsFrame(state.options.playback.logs_dir, listLogs(state.options.playback.logs_dir)));
  } else if (const auto* open = std::get_if<PlaybackOpenRequest>(&request)) {
    openPlayback(state, id, session, open->path);
  }
}

void handleRequest(bus::Runtime& rt, State& state, const web::Incoming& incoming) {
  std::string error;
  const auto request = parseBrowserRequest(incoming.text, &error);
  const auto known = state.sessions.find(incoming.session);
  if (known == state.sessions.end()) return;  // it closed in the meantime
  Session& session = known->second;
  if (!request) {
    if (++state.bad_requests <= 3) spdlog::warn("dashboard: dropped a browser message: {}", error);
    return state.notice(incoming.session, "error", "dropped: " + error);
  }
  if (isAction(*request)) {
    const bool live_only = !std::holds_alternative<LogsRequest>(*request) && !std::holds_alternative<PlaybackOpenRequest>(*request);
    std::string refusal;
    if (!incoming.authorized) refusal = "this page has no token (open the URL with ?token=...)";
    else if (live_only && session.playback) refusal = "this page is playing a log back: go back to live first";
    if (!refusal.empty()) {
      if (++state.refused <= 3) spdlog::warn("dashboard: refused a request: {}", refusal);
      return state.notice(incoming.session, "error", refusal);
    }
    return act(rt, state, incoming.session, session, *request);
  }
  if (const auto* plot = std::get_if<PlotRequest>(&*request)) handlePlot(state, incoming.session, session, *plot);
  if (const auto* fields = std::get_if<FieldsRequest>(&*request)) handleFields(state, incoming.session, session, *fields);
  if (const auto* control = std::get_if<PlaybackControlRequest>(&*request)) handlePlayback(state, incoming.session, session, *control);
}

// Sessions that went away while driving, or went silent, get one stop each.
void teleopWatchdog(bus::Runtime& rt, State& state) {
  const auto timeout = std::chrono::duration<double>(state.options.teleop.timeout_s);
  for (auto& [id, session] : state.sessions) {
    if (session.driving && Clock::now() - session.last_teleop > timeout) {
      publishTeleop(rt, state, 0.0, 0.0);
      session.driving = false;
      ++state.teleop_stops;
    }
  }
}

void tick(bus::Runtime& rt, State& state) {
  for (const web::SessionEvent& event : state.server.takeSessionEvents()) {
    if (event.opened) {
      state.sessions[event.session].authorized = event.authorized;
      state.server.sendTo(event.session, helloFrame(event.session, event.authorized, state.options));
      continue;
    }
    auto it = state.sessions.find(event.session);
    if (it == state.sessions.end()) continue;
    if (it->second.driving) {
      publishTeleop(rt, state, 0.0, 0.0);
      ++state.teleop_stops;
    }
    if (it->second.playback) state.server.clearRoom(it->second.playback->sink.room());
    state.live_plots.removeSession(event.session);
    state.sessions.erase(it);
  }
  for (const web::Incoming& incoming : state.server.takeIncoming()) handleRequest(rt, state, incoming);
  teleopWatchdog(rt, state);
  state.live->flush();
  const double now_s = wallSeconds();
  for (auto& [id, session] : state.sessions) {
    if (!session.playback) continue;
    PlaybackRoom& room = *session.playback;
    room.playback.tick(now_s);
    if (now_s - room.last_state_s >= 0.2) {
      room.last_state_s = now_s;
      room.sink.sticky("playback", room.playback.stateFrame());
    }
  }
}

}  // namespace

void attachDashboard(bus::Runtime& rt, const DashboardOptions& options) {
  requireAssets(options.static_dir);
  const char* token_env = std::getenv("CAIRN_DASHBOARD_TOKEN");
  const Access access = resolveAccess(options, token_env ? token_env : "");
  auto state = std::make_shared<State>(access.web, options);
  state->live = std::make_unique<DashboardView>(rt.bus(), state->live_sink, state->live_plots, state->live_alignment, options);
  state->server.start();
  if (access.token_source != "config" && access.token_source != "environment") {
    writeTokenFile(access.token_source, access.token);
    // A person at a terminal gets the link; a log (procman's pipe) does not.
    if (isatty(STDERR_FILENO)) {
      std::fprintf(stderr, "open http://%s:%d/?token=%s\n", options.bind_address.c_str(), state->server.port(),
                   access.token.c_str());
    }
  }
  // The token itself stays out of the log (procman keeps every line of it).
  spdlog::info("dashboard: http://{}:{}/ ({}; control needs ?token=, from the {}{})", options.bind_address,
               state->server.port(), access.web.stream_needs_token ? "view and control need the token" : "view open on this machine",
               access.token_source == "config" || access.token_source == "environment" ? "" : "file ", access.token_source);

  rt.every(0.05, [&rt, state] { tick(rt, *state); });
  rt.every(1.0, [&rt, state] {
    state->live->everySecond();
    const auto stats = state->server.stats();
    int playbacks = 0;
    for (const auto& [id, s] : state->sessions) playbacks += s.playback ? 1 : 0;
    rt.setState("clients " + std::to_string(stats.clients) + ", playbacks " + std::to_string(playbacks) + ", frames sent " +
                std::to_string(stats.frames_sent) + ", dropped " + std::to_string(stats.frames_dropped) + ", bad requests " +
                std::to_string(state->bad_requests) + ", refused " + std::to_string(state->refused) + ", teleop stops " +
                std::to_string(state->teleop_stops));
  });
  rt.onShutdown([&rt, state] {
    for (auto& [id, session] : state->sessions) {
      if (session.driving) publishTeleop(rt, *state, 0.0, 0.0);
    }
    state->sessions.clear();
    state->server.stop();
  });
}

}  // namespace cairn::dashboard
