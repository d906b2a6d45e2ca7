#include "nodes/procman_messages.h"

namespace cairn::procman {
namespace {

bool parseState(const std::string& text, CommandState* state) {
  for (CommandState s : {CommandState::kStopped, CommandState::kRunning, CommandState::kStopping, CommandState::kExited,
                         CommandState::kFailedToStart, CommandState::kCrashLoop, CommandState::kWaitingRestart}) {
    if (toString(s) == text) {
      *state = s;
      return true;
    }
  }
  return false;
}

std::string joinCommandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) {
    const bool quote = a.empty() || a.find_first_of(" \t\"") != std::string::npos;
    line += (line.empty() ? "" : " ") + (quote ? "'" + a + "'" : a);
  }
  return line;
}

}  // namespace

cairn::pm_orders_t toMsg(Utime utime, const std::string& sheriff, const std::string& deployment,
                         const std::vector<CommandOrder>& orders) {
  cairn::pm_orders_t msg;
  msg.utime = utime;
  msg.sheriff = sheriff;
  msg.deployment = deployment;
  for (const auto& o : orders) {
    cairn::pm_command_order_t c;
    c.name = o.spec.name;
    c.host = o.host;
    c.group = o.group;
    c.exec = joinCommandLine(o.spec.argv);
    c.working_directory = o.spec.working_directory;
    c.env = o.spec.env;
    c.num_env = static_cast<int32_t>(c.env.size());
    c.run = o.run;
    c.restart = toString(o.spec.restart);
    c.stop_timeout_s = o.spec.stop_timeout_s;
    c.restart_generation = o.restart_generation;
    msg.commands.push_back(c);
  }
  msg.num_commands = static_cast<int32_t>(msg.commands.size());
  return msg;
}

std::vector<CommandOrder> fromMsg(const cairn::pm_orders_t& msg, int* ignored) {
  std::vector<CommandOrder> orders;
  *ignored = 0;
  for (const auto& c : msg.commands) {
    CommandOrder o;
    o.spec.name = c.name;
    o.host = c.host;
    o.group = c.group;
    o.spec.working_directory = c.working_directory;
    o.spec.env = c.env;
    o.spec.stop_timeout_s = c.stop_timeout_s > 0 ? c.stop_timeout_s : 3.0;
    o.run = c.run;
    o.restart_generation = c.restart_generation;
    if (c.name.empty() || !splitCommandLine(c.exec, &o.spec.argv) || !parseRestartPolicy(c.restart, &o.spec.restart)) {
      ++*ignored;
      continue;
    }
    orders.push_back(std::move(o));
  }
  return orders;
}

cairn::pm_deputy_info_t toMsg(Utime utime, const std::string& host, int pid, int64_t orders_received,
                              int64_t orders_ignored, const std::vector<DeputyCommandStatus>& statuses) {
  cairn::pm_deputy_info_t msg;
  msg.utime = utime;
  msg.host = host;
  msg.pid = pid;
  msg.orders_received = orders_received;
  msg.orders_ignored = orders_ignored;
  for (const auto& s : statuses) {
    cairn::pm_command_status_t c;
    c.name = s.status.name;
    c.state = toString(s.status.state);
    c.pid = s.status.pid;
    c.exit_code = s.status.exit_code;
    c.restarts = s.status.restarts;
    c.restart_generation = s.restart_generation;
    c.cpu_percent = s.status.cpu_percent;
    c.rss_bytes = s.status.rss_bytes;
    c.uptime_s = s.status.uptime_s;
    c.last_error = s.status.last_error;
    msg.commands.push_back(c);
  }
  msg.num_commands = static_cast<int32_t>(msg.commands.size());
  return msg;
}

std::vector<DeputyCommandStatus> fromMsg(const cairn::pm_deputy_info_t& msg) {
  std::vector<DeputyCommandStatus> statuses;
  for (const auto& c : msg.commands) {
    DeputyCommandStatus s;
    if (!parseState(c.state, &s.status.state)) continue;
    s.status.name = c.name;
    s.status.pid = c.pid;
    s.status.exit_code = c.exit_code;
    s.status.restarts = c.restarts;
    s.status.cpu_percent = c.cpu_percent;
    s.status.rss_bytes = c.rss_bytes;
    s.status.uptime_s = c.uptime_s;
    s.status.last_error = c.last_error;
    s.restart_generation = c.restart_generation;
    statuses.push_back(s);
  }
  return statuses;
}

}  // namespace cairn::procman
