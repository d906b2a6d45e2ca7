#include "control/sheriff.h"

#include <cstdio>

namespace cairn::procman {

Sheriff::Sheriff(Deployment deployment) : deployment_(std::move(deployment)) {
  for (const auto& c : deployment_.commands) {
    wanted_[c.name] = c.auto_start;
    generation_[c.name] = 0;
  }
}

bool Sheriff::start(const std::string& target) {
  const auto names = deployment_.select(target);
  for (const auto& n : names) wanted_[n] = true;
  return !names.empty();
}

bool Sheriff::stop(const std::string& target) {
  const auto names = deployment_.select(target);
  for (const auto& n : names) wanted_[n] = false;
  return !names.empty();
}

bool Sheriff::restart(const std::string& target) {
  const auto names = deployment_.select(target);
  for (const auto& n : names) {
    wanted_[n] = true;
    ++generation_[n];
  }
  return !names.empty();
}

std::vector<CommandOrder> Sheriff::orders() const {
  std::vector<CommandOrder> orders;
  for (const auto& c : deployment_.commands) {
    bool run = wanted_.at(c.name);
    for (const auto& d : c.depends_on) run = run && stateOf(d) == "running";
    orders.push_back(toOrder(c, run, generation_.at(c.name)));
  }
  return orders;
}

void Sheriff::onDeputyStatus(const std::string& host, const std::vector<DeputyCommandStatus>& statuses, double now_s) {
  for (const auto& s : statuses) {
    const CommandOptions* c = deployment_.find(s.status.name);
    if (!c || (c->host != host && host != "*")) continue;  // not ours: another deployment's
    reported_[s.status.name] = {host, s, now_s};
  }
}

std::string Sheriff::stateOf(const std::string& name) const {
  const auto it = reported_.find(name);
  return it == reported_.end() ? "unknown" : toString(it->second.status.status.state);
}

const ReportedStatus* Sheriff::reported(const std::string& name) const {
  const auto it = reported_.find(name);
  return it == reported_.end() ? nullptr : &it->second;
}

bool Sheriff::allIn(const std::string& target, const std::string& state) const {
  const auto names = deployment_.select(target);
  for (const auto& n : names) {
    if (stateOf(n) != state) return false;
  }
  return !names.empty();
}

std::string Sheriff::table() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-18s %-10s %-12s %-16s %7s %5s %8s %7s %9s\n", "command", "host", "group", "state",
                "pid", "exit", "restarts", "cpu%", "rss MB");
  out += line;
  for (const auto& c : deployment_.commands) {
    const ReportedStatus* r = reported(c.name);
    const CommandStatus s = r ? r->status.status : CommandStatus{};
    std::snprintf(line, sizeof line, "%-18s %-10s %-12s %-16s %7d %5d %8d %7.1f %9.1f\n", c.name.c_str(),
                  c.host.c_str(), c.group.c_str(), stateOf(c.name).c_str(), s.pid, s.exit_code, s.restarts,
                  s.cpu_percent, static_cast<double>(s.rss_bytes) / 1e6);
    out += line;
  }
  return out;
}

}  // namespace cairn::procman
