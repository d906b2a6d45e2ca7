#pragma once

// Runs cairn-mapper offline as a child process and reads back its trajectory.

#include <string>
#include <vector>

#include "io/stamped_pose.h"

namespace cairn::calibrate {

struct MapperRun {
  std::string executable;   // cairn-mapper
  std::string config_path;  // a mapper config
  std::string log_path;
  std::string work_prefix;  // files written: PREFIX.tum, PREFIX_mapper.lcmlog, PREFIX_mapper.txt
};

// Throws std::runtime_error naming the output file when the mapper fails.
io::Trajectory runMapper(const MapperRun& run);

// A mapper config that extends `base_config` and sets process.lidar_mount_xyyaw.
void writeMapperConfig(const std::string& path, const std::string& base_config, const std::vector<double>& mount_xyyaw);

}  // namespace cairn::calibrate
