#include "control/deployment.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace cairn::procman {

bool CommandOptions::isValid(std::string* error) const {
  std::vector<std::string> argv;
  if (name.empty()) {
    *error = "a command needs a name";
  } else if (!splitCommandLine(exec, &argv)) {
    *error = "command '" + name + "': exec is empty or has an unterminated quote";
  } else if (std::any_of(env.begin(), env.end(), [](const std::string& e) { return e.find('=') == std::string::npos; })) {
    *error = "command '" + name + "': env entries are NAME=value";
  } else {
    return true;
  }
  return false;
}

bool Deployment::isValid(std::string* error) const {
  std::set<std::string> names;
  for (const auto& c : commands) {
    if (!names.insert(c.name).second) {
      *error = "duplicate command name '" + c.name + "'";
      return false;
    }
    if (std::find(hosts.begin(), hosts.end(), c.host) == hosts.end()) {
      *error = "command '" + c.name + "' runs on unknown host '" + c.host + "'";
      return false;
    }
  }
  for (const auto& c : commands) {
    for (const auto& d : c.depends_on) {
      if (!names.count(d)) {
        *error = "command '" + c.name + "' depends on unknown command '" + d + "'";
        return false;
      }
    }
  }
  // Depth-first search for a cycle: 1 = on the current path, 2 = done.
  std::map<std::string, int> mark;
  std::vector<std::string> path;
  std::function<bool(const std::string&)> cyclic = [&](const std::string& n) {
    if (mark[n] == 1) {
      path.push_back(n);
      return true;
    }
    if (mark[n] == 2) return false;
    mark[n] = 1;
    path.push_back(n);
    for (const auto& d : find(n)->depends_on) {
      if (cyclic(d)) return true;
    }
    path.pop_back();
    mark[n] = 2;
    return false;
  };
  for (const auto& c : commands) {
    if (cyclic(c.name)) {
      std::string cycle;
      for (const auto& n : path) cycle += (cycle.empty() ? "" : " -> ") + n;
      *error = "dependency cycle: " + cycle;
      return false;
    }
  }
  return true;
}

const CommandOptions* Deployment::find(const std::string& name) const {
  for (const auto& c : commands) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<std::string> Deployment::select(const std::string& name_or_group) const {
  std::vector<std::string> selected;
  for (const auto& c : commands) {
    if (name_or_group == "all" || c.name == name_or_group || c.group == name_or_group) selected.push_back(c.name);
  }
  return selected;
}

Deployment loadDeployment(const std::string& path) { return options::loadFile<Deployment>(path); }

CommandOrder toOrder(const CommandOptions& command, bool run, int restart_generation) {
  CommandOrder order;
  order.spec.name = command.name;
  splitCommandLine(command.exec, &order.spec.argv);
  order.spec.env = command.env;
  order.spec.working_directory = command.working_directory;
  parseRestartPolicy(command.restart, &order.spec.restart);
  order.spec.stop_timeout_s = command.stop_timeout_s;
  order.host = command.host;
  order.group = command.group;
  order.run = run;
  order.restart_generation = restart_generation;
  return order;
}

}  // namespace cairn::procman
