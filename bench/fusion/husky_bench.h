#pragma once

#include <optional>

#include "bench_result.h"

namespace cairn::bench {

// robot_localization's test1.bag through cairn-import and cairn-fusion: final x, y
// against its EKF/UKF regression targets, and path error against the GPS track.
// nullopt with a reason when the importer is not there or fails.
std::optional<BenchPart> huskyBench(const std::string& out_dir, const std::string& bag, std::string* reason);

}  // namespace cairn::bench
