#pragma once

// A deployment file (configs/procman/*.yaml): hosts, and commands with their host,
// group, command line, restart policy and dependencies.

#include <string>
#include <vector>

#include "control/deputy.h"
#include "core/options.h"

namespace cairn::procman {

struct CommandOptions {
  std::string name;
  std::string host;
  std::string group;
  std::string exec;
  std::vector<std::string> env;
  std::string working_directory;
  bool auto_start = true;
  std::string restart = "on_failure";
  std::vector<std::string> depends_on;
  double stop_timeout_s = 3.0;
  template <class V> void visit(V& v) {
    v("name", name);
    v("host", host);
    v("group", group);
    v("exec", exec);
    v("env", env);
    v("working_directory", working_directory);
    v("auto_start", auto_start);
    v("restart", restart, options::OneOf{"never", "on_failure", "always"});
    v("depends_on", depends_on);
    v("stop_timeout_s", stop_timeout_s, options::Range(0.05, 120.0));
  }
  bool isValid(std::string* error) const;
};

struct Deployment {
  std::string name;
  std::vector<std::string> hosts;
  std::vector<CommandOptions> commands;
  template <class V> void visit(V& v) {
    v("name", name);
    v("hosts", hosts);
    v("commands", commands);
  }
  // Duplicate names, unknown hosts or dependencies, and dependency cycles.
  bool isValid(std::string* error) const;

  const CommandOptions* find(const std::string& name) const;
  // Names of the commands in `name_or_group` ("all" for every command); empty if none.
  std::vector<std::string> select(const std::string& name_or_group) const;
};

Deployment loadDeployment(const std::string& path);
CommandOrder toOrder(const CommandOptions& command, bool run, int restart_generation);

}  // namespace cairn::procman
