#include "mapper_child.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/tum.h"

extern char** environ;

namespace cairn::calibrate {

io::Trajectory runMapper(const MapperRun& run) {
  const std::string tum = run.work_prefix + ".tum", out_log = run.work_prefix + "_mapper.lcmlog",
                    console = run.work_prefix + "_mapper.txt";
  std::vector<std::string> args{run.executable, "--config", run.config_path, "--offline", run.log_path,
                                "-o",           out_log,    "--trajectory-out", tum};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, console.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, run.executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error(run.executable + ": cannot start");
  int status = 0;
  waitpid(pid, &status, 0);
  std::filesystem::remove(out_log);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(run.executable + " failed on " + run.log_path + "; see " + console);
  }
  io::TumReadResult result = io::readTum(tum);
  return std::move(result.trajectory);
}

void writeMapperConfig(const std::string& path, const std::string& base_config, const std::vector<double>& mount) {
  std::ofstream out(path);
  char line[512];
  // Only the trajectory is read back: maps and trajectories on the bus once an hour. The pass
  // logs are de-skewed by the calibrator with the model under test, and sweeps it left as
  // recorded are restamped to mid-sweep, so the mapper must not de-skew them again.
  std::snprintf(line, sizeof(line),
                "process: {lidar_mount_xyyaw: [%.9g, %.9g, %.9g], map_period_s: 3600.0, trajectory_period_s: 3600.0, "
                "deskew: {enabled: false, max_extrapolation_s: 0.05}}\n",
                mount[0], mount[1], mount[2]);
  out << "# Written by cairn-calibrate: the declared mapper config with the corrected lidar mount.\n"
      << "extends: " << std::filesystem::absolute(base_config).string() << "\n"
      << line;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace cairn::calibrate
