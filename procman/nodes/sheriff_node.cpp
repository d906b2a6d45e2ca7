#include "nodes/sheriff_node.h"

#include "control/monotonic_clock.h"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <spdlog/spdlog.h>

#include "nodes/procman_messages.h"
#include "cairn/pm_output_t.hpp"
#include "cairn/pm_sheriff_command_t.hpp"

namespace cairn::procman {
namespace {

// Reads whole lines from stdin without blocking.
bool readStdinLine(std::string* buffer, std::string* line) {
  pollfd fd{0, POLLIN, 0};
  while (poll(&fd, 1, 0) > 0 && (fd.revents & POLLIN)) {
    char c;
    if (read(0, &c, 1) != 1) return false;
    if (c == '\n') {
      *line = *buffer;
      buffer->clear();
      return true;
    }
    *buffer += c;
  }
  return false;
}

class Console {
 public:
  Console(bus::Runtime& rt, std::shared_ptr<Sheriff> sheriff, SheriffConsoleOptions options)
      : rt_(rt), sheriff_(std::move(sheriff)), options_(std::move(options)) {
    if (!options_.script_path.empty()) {
      std::ifstream in(options_.script_path);
      if (!in) throw options::Error(options_.script_path + ": cannot open script");
      for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] != '#') {
          script_.push_back(line);
        }
      }
    }
  }

  void publishOrders() {
    rt_.bus().publish("PM_ORDERS", toMsg(rt_.now(), rt_.name(), sheriff_->deployment().name, sheriff_->orders()));
  }

  // A command from another front end; only actions, never waits or quit.
  void remote(const std::string& line) {
    std::istringstream words(line);
    std::string verb;
    words >> verb;
    if (verb == "start" || verb == "stop" || verb == "restart") {
      execute(line, false);
    } else {
      spdlog::warn("sheriff: ignored remote command '{}'", line);
    }
  }

  void tick() {
    std::string line;
    if (options_.read_stdin && readStdinLine(&stdin_buffer_, &line)) execute(line, false);
    runScript();
    reportChanges();
  }

 private:
  // Returns true when the command is done (a wait that is not met yet returns false).
  bool execute(const std::string& line, bool from_script) {
    std::istringstream words(line);
    std::string verb, target, state;
    words >> verb;
    bool known = true;
    if (verb == "start") known = (words >> target) && sheriff_->start(target);
    else if (verb == "stop") known = (words >> target) && sheriff_->stop(target);
    else if (verb == "restart") known = (words >> target) && sheriff_->restart(target);
    else if (verb == "status") std::cout << sheriff_->table() << std::flush;
    else if (verb == "quit") rt_.requestStop(0);
    else if (verb == "wait") return wait(words, from_script);
    else if (!verb.empty()) known = false;
    if (!known) spdlog::warn("sheriff: cannot do '{}' (commands: start|stop|restart NAME|GROUP|all, wait, status, quit)", line);
    if (verb == "start" || verb == "stop" || verb == "restart") publishOrders();
    return true;
  }

  bool wait(std::istringstream& words, bool from_script) {
    std::string state, target;
    double timeout_s = 30.0;
    words >> state >> target >> timeout_s;
    if (wait_started_s_ < 0) wait_started_s_ = monotonicSeconds();
    if (sheriff_->allIn(target, state)) {
      wait_started_s_ = -1;
      return true;
    }
    if (monotonicSeconds() - wait_started_s_ > timeout_s) {
      spdlog::error("sheriff: '{}' not {} after {} s", target, state, timeout_s);
      std::cout << sheriff_->table() << std::flush;
      wait_started_s_ = -1;
      if (from_script) rt_.requestStop(1);
      return true;
    }
    return false;
  }

  void runScript() {
    while (!script_.empty()) {
      if (!execute(script_.front(), true)) return;
      script_.pop_front();
      if (script_.empty() && options_.quit_after_script) rt_.requestStop(0);
    }
  }

  // One line per state change, so that a log (or a test) can follow the deployment.
  void reportChanges() {
    for (const auto& c : sheriff_->deployment().commands) {
      const ReportedStatus* r = sheriff_->reported(c.name);
      const std::string state = sheriff_->stateOf(c.name);
      const int pid = r ? r->status.status.pid : 0;
      const std::string key = state + "/" + std::to_string(pid);
      if (last_[c.name] == key) continue;
      last_[c.name] = key;
      std::cout << "sheriff: " << c.name << "@" << c.host << " " << state << " pid " << pid
                << (r && !r->status.status.last_error.empty() ? " (" + r->status.status.last_error + ")" : "")
                << std::endl;
      // A command that went down shows why: the last lines it wrote.
      const bool failing = state == "crash_loop" || state == "failed_to_start" ||
                           ((state == "exited" || state == "waiting_restart") && r && r->status.status.exit_code != 0);
      const auto lines = output_.find(c.name);
      if (failing && lines != output_.end()) {
        for (const std::string& line : lines->second) std::cout << "  " << c.name << " | " << line << "\n";
        std::cout << std::flush;
      }
    }
  }

 public:
  // PM_OUTPUT: the last few lines of each command, for reportChanges.
  void onOutput(const cairn::pm_output_t& msg) {
    for (size_t i = 0; i < msg.command.size() && i < msg.line.size(); ++i) {
      if (output_.size() >= 1000 && !output_.count(msg.command[i])) continue;  // names come from the bus
      auto& lines = output_[msg.command[i]];
      lines.push_back(msg.line[i].substr(0, 300));
      if (lines.size() > kOutputLines) lines.pop_front();
    }
  }

 private:
  static constexpr size_t kOutputLines = 8;
  std::map<std::string, std::deque<std::string>> output_;

  bus::Runtime& rt_;
  std::shared_ptr<Sheriff> sheriff_;
  SheriffConsoleOptions options_;
  std::deque<std::string> script_;
  std::string stdin_buffer_;
  double wait_started_s_ = -1;
  std::map<std::string, std::string> last_;
};

}  // namespace

void attachSheriff(bus::Runtime& rt, std::shared_ptr<Sheriff> sheriff, const SheriffConsoleOptions& console_options) {
  auto console = std::make_shared<Console>(rt, sheriff, console_options);
  rt.bus().subscribe<cairn::pm_deputy_info_t>("PM_DEPUTY_INFO", [sheriff](const cairn::pm_deputy_info_t& msg) {
    sheriff->onDeputyStatus(msg.host, fromMsg(msg), monotonicSeconds());
  });
  rt.bus().subscribe<cairn::pm_output_t>("PM_OUTPUT", [console](const cairn::pm_output_t& msg) { console->onOutput(msg); });
  rt.bus().subscribe<cairn::pm_sheriff_command_t>("PM_SHERIFF_COMMAND", [console](const cairn::pm_sheriff_command_t& msg) {
    console->remote(msg.command);
  });
  rt.every(1.0, [console] { console->publishOrders(); });
  rt.every(0.05, [console] { console->tick(); });
  console->publishOrders();
}

}  // namespace cairn::procman
