#pragma once

// A deployment file of configs/procman/ as scripts/run.sh starts it, with only its paths
// moved for a test: this build's binaries, the log in a temporary folder and the dashboard
// on the given port (0: any free one). Everything else as in the file.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/process.h"

namespace cairn::testing {

// `replacements` (pattern, text) are applied after, e.g. to give a process a test's config.
inline std::string deploymentForTest(const std::string& file, const std::string& dir, int dashboard_port,
                                     const std::vector<std::pair<std::string, std::string>>& replacements = {}) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s = std::regex_replace(s, std::regex("exec: build/bin/"), "exec: " + binDir() + "/");
  s = std::regex_replace(s, std::regex(" logs/"), " " + dir + "/");
  s = std::regex_replace(s, std::regex("(cairn-dashboard --config \\S+)"), "$1 --port " + std::to_string(dashboard_port));
  for (const auto& [pattern, replacement] : replacements) s = std::regex_replace(s, std::regex(pattern), replacement);
  const std::string path = dir + "/deployment.yaml";
  std::ofstream(path) << s;
  return path;
}

// An empty temporary folder for one run.
inline std::string freshDir(const std::string& suite) {
  const std::string dir = tempPath(suite, "run");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// cairn-procman up `file` on its own LCM port (from the pid and `port_offset`, loopback
// only), its output in dir/procman.log and dir/logs; the processes inherit the URL and the
// dashboard's token.
struct DeploymentRun {
  std::string url;
  std::unique_ptr<ChildProcess> procman;
};
inline DeploymentRun upDeployment(const std::string& file, const std::string& dir, int port_offset, const std::string& token) {
  DeploymentRun run;
  run.url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + port_offset) % 20000) + "?ttl=0";
  ::setenv("LCM_DEFAULT_URL", run.url.c_str(), 1);
  ::setenv("CAIRN_DASHBOARD_TOKEN", token.c_str(), 1);
  run.procman = std::make_unique<ChildProcess>(
      std::vector<std::string>{binDir() + "/cairn-procman", "up", file, "--lcm-url", run.url, "--no-stdin", "--log-dir", dir + "/logs"},
      dir + "/procman.log");
  return run;
}

// The LCM log(s) the logger wrote into dir (cairn-<name>-<time>.lcmlog, split numbers too).
inline std::vector<std::string> deploymentLogs(const std::string& dir) {
  std::vector<std::string> logs;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".lcmlog") != std::string::npos && name.find(".tmp") == std::string::npos && entry.file_size() > 0) {
      logs.push_back(entry.path().string());
    }
  }
  return logs;
}

}  // namespace cairn::testing
