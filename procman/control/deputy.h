#pragma once

// The deputy of one host, without any bus: it holds the commands the latest orders
// give its host and keeps each in the state the orders ask for. Orders are the full
// desired state, so a restarted deputy rebuilds everything from the next one.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "control/lcm_url.h"
#include "control/managed_command.h"

namespace cairn::procman {

struct CommandOrder {
  CommandSpec spec;
  std::string host;
  std::string group;
  bool run = false;
  int restart_generation = 0;
};

struct DeputyCommandStatus {
  CommandStatus status;
  int restart_generation = 0;
};

struct OutputLine {
  std::string command;
  std::string line;
};

class Deputy {
 public:
  // host "*" takes the commands of every host (the one-machine all-in-one).
  Deputy(std::string host, std::string log_dir, BackOffOptions back_off = {});
  ~Deputy();

  void applyOrders(const std::vector<CommandOrder>& orders);
  void tick(double now_s);
  std::vector<DeputyCommandStatus> statuses() const;
  std::vector<OutputLine> takeOutput();
  // Stops every command (with the usual escalation) and waits for them; returns true
  // if all ended within timeout_s.
  bool stopAll(double timeout_s);
  bool anyAlive() const;
  const std::string& host() const { return host_; }
  // The recv_buf_size every command's udpm LCM URL asks for unless it names one (lcm_url.h).
  void setLcmReceiveBuffer(long bytes) { lcm_receive_buffer_bytes_ = bytes; }

 private:
  struct Entry {
    std::unique_ptr<ManagedCommand> command;
    int restart_generation = 0;
    bool ordered = true;  // false once the orders no longer name it: stop, then forget
  };
  bool mine(const CommandOrder& order) const { return host_ == "*" || order.host == host_; }
  CommandSpec withLcmUrl(CommandSpec spec) const;

  std::string host_;
  std::string log_dir_;
  BackOffOptions back_off_;
  long lcm_receive_buffer_bytes_ = kDefaultLcmReceiveBufferBytes;
  std::map<std::string, Entry> commands_;
};

}  // namespace cairn::procman
