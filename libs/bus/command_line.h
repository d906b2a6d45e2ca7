#pragma once

// The command line of a cairn process: what its --help says (cairn-<program>, one line of
// what it does, its channels in and out) and which of the standard flags it takes, from the
// modes it has. A process without an offline mode is not offered --offline.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/time.h"

namespace cairn::bus {

// The offline modes of a process (or-ed); each brings its flags.
enum OfflineModes : unsigned {
  kLiveOnly = 0,
  kReplaysLog = 1,  // --offline IN.lcmlog -o OUT.lcmlog [--copy-input]: the handlers over a log
  kGenerates = 2,   // --duration S -o OUT.lcmlog [--start-utime U]: a source without input
};

// Each main declares this once, beside its setup:
//   const bus::ProcessInfo kInfo{"mapper", "graph SLAM ...", {"LIDAR_SCAN", "ODOM_WHEEL"}, {"MAP", "POSE_MAP"}};
struct ProcessInfo {
  std::string program;               // the binary is cairn-<program>; also the default --name
  std::string summary;               // one line: what it does
  std::vector<std::string> inputs;   // channels it reads (the defaults; a config may rename them)
  std::vector<std::string> outputs;  // channels it writes, besides STATUS_<NAME>
  unsigned offline = kReplaysLog;    // OfflineModes
  bool config = true;                // --config FILE
  bool replaysLog() const { return (offline & kReplaysLog) != 0; }
  bool generates() const { return (offline & kGenerates) != 0; }
};

struct ProcessFlags {
  std::string config_path;     // --config
  std::string offline_input;   // --offline
  std::string offline_output;  // -o
  double duration_s = 0.0;     // --duration: offline without input, timers only (sources)
  Utime start_utime = 1'700'000'000'000'000;  // --start-utime: log time of a --duration run
  bool copy_input = false;     // --copy-input: also copy the input events to the output
  // --progress: the offline progress line (offline_progress.h) on stderr even when it is not a
  // terminal (to a terminal it always comes), every progress_interval_s of wall time.
  bool progress = false;
  double progress_interval_s = 1.0;
  std::string lcm_url;         // --lcm-url (live only)
  std::string name;            // --name: status channel and log name
  std::string log_level = "info";
};

// STATUS_<NAME>: the channel of a process's heartbeat (dashes become underscores).
std::string statusChannelOf(const std::string& name);

// The description --help prints above the usage: the summary and the channels.
std::string helpText(const ProcessInfo& info);

// Adds the standard flags `info`'s modes call for, writing into `flags`.
void addStandardFlags(CLI::App& app, const ProcessInfo& info, ProcessFlags& flags);

}  // namespace cairn::bus
