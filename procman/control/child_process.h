#pragma once

// One running child: started in its own process group (signals reach everything it
// starts) under a keeper that kills the whole group when the deputy dies, however it
// dies; output read through a pipe.

#include <sys/types.h>

#include <optional>
#include <string>

#include "control/command_spec.h"
#include "control/output_buffer.h"

namespace cairn::procman {

class ChildProcess {
 public:
  // Starts the command; on failure (e.g. exec of a missing program) returns nullopt
  // and sets *error.
  static std::optional<ChildProcess> start(const CommandSpec& spec, std::string* error);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();  // kills the group if it still runs

  pid_t pid() const { return pid_; }
  // Sends sig to the whole process group.
  void signal(int sig) const;
  // Reads pending output into `out` and reaps the child if it ended; returns its exit
  // code (128 + signal) once it has.
  std::optional<int> poll(OutputBuffer* out);

 private:
  ChildProcess(pid_t pid, int output_fd) : pid_(pid), output_fd_(output_fd) {}
  void drain(OutputBuffer* out);

  pid_t pid_ = -1;
  int output_fd_ = -1;
  std::optional<int> exit_code_;
};

// CPU (percent of one core since the last sample) and resident memory of a child's process
// group, its keeper (the leader) left out: a wrapper script and what it starts count together.
class ResourceSampler {
 public:
  // Returns false once no process of the group is left.
  bool sampleGroup(pid_t group, double now_s);
  double cpuPercent() const { return cpu_percent_; }
  long rssBytes() const { return rss_bytes_; }

 private:
  double last_cpu_s_ = -1.0;
  double last_now_s_ = 0.0;
  double cpu_percent_ = 0.0;
  long rss_bytes_ = 0;
};

}  // namespace cairn::procman
