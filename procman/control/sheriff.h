#pragma once

// The sheriff's logic, without any bus: what each command should be doing, given the
// user's actions and dependencies, and what the deputies report.

#include <map>
#include <string>
#include <vector>

#include "control/deployment.h"

namespace cairn::procman {

struct ReportedStatus {
  std::string host;
  DeputyCommandStatus status;
  double received_s = 0.0;
};

class Sheriff {
 public:
  explicit Sheriff(Deployment deployment);

  // User actions on a command, a group or "all"; false if nothing matches.
  bool start(const std::string& target);
  bool stop(const std::string& target);
  bool restart(const std::string& target);

  // Orders for every command: run only when wanted and every dependency is running.
  std::vector<CommandOrder> orders() const;
  void onDeputyStatus(const std::string& host, const std::vector<DeputyCommandStatus>& statuses, double now_s);

  // The last reported state ("unknown" before any report).
  std::string stateOf(const std::string& name) const;
  const ReportedStatus* reported(const std::string& name) const;
  // True when every selected command is in `state`.
  bool allIn(const std::string& target, const std::string& state) const;
  std::string table() const;
  const Deployment& deployment() const { return deployment_; }

 private:
  Deployment deployment_;
  std::map<std::string, bool> wanted_;
  std::map<std::string, int> generation_;
  std::map<std::string, ReportedStatus> reported_;
};

}  // namespace cairn::procman
