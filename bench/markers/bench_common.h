#pragma once

// What both marker benches share: a clock, scoring a localizer over frames, metrics as
// JSON and as table cells.

#include <chrono>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "markers/dataset.h"
#include "markers/localization.h"
#include "markers/metrics.h"

namespace cairn::markers {

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct SplitScore {
  PoseMetrics metrics;
  double coverage = 0.0;           // frames with a pose
  double seconds_per_frame = 0.0;  // localizing, over all frames
};

// Scores `localize` over `frames` against their truth.
SplitScore scoreFrames(const std::vector<Frame>& frames, const std::function<LocalizationResult(const Frame&)>& localize);

nlohmann::json toJson(const RegressionMetrics& m);
nlohmann::json toJson(const SplitScore& s);
// One "x / y / θ" MAE cell: mm, mm, degrees ("–" without poses).
std::string maeCell(const PoseMetrics& m);
std::string fixed(double value, int decimals);

}  // namespace cairn::markers
