#pragma once

// Wheel odometry and each filter's POSE_ODOM on one input log, by name.

#include <string>
#include <utility>
#include <vector>

#include "bench_result.h"
#include "tracks.h"

namespace cairn::bench {

using NamedTracks = std::vector<std::pair<std::string, Track>>;

// Runs cairn-fusion offline with each filter's config over input_log (outputs go to
// out_prefix + name + ".lcmlog"); the first entry is the log's own wheel odometry.
NamedTracks estimatesFor(const std::vector<FilterRun>& filters, const std::string& input_log,
                         const std::string& out_prefix);

}  // namespace cairn::bench
