#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "localization/localizer_factory.h"
#include "sim_data.h"

namespace cairn::bench {

using LocalizerMaker = std::function<std::unique_ptr<localization::Localizer>(int seed)>;

// Microseconds per particle per update (likelihood-field weighing alone and the whole
// AMCL update), at several particle counts; the largest count that fits a 10 Hz scan.
nlohmann::json updateCost(const SimRun& run, const localization::LocalizerOptions& options);

// Global localization from `starts` random frames: distance driven until the error
// stays below 0.2 m for the rest of a `window_s` run.
nlohmann::json globalLocalization(const SimRun& run, const LocalizerMaker& make,
                                  const localization::BeamSelectionOptions& beams, int starts, double window_s);

// Kidnapping: localized from the truth, then carried to a later part of the run without
// the odometry noticing; time until the error stays below 0.2 m.
nlohmann::json kidnapping(const SimRun& run, const LocalizerMaker& make, const localization::BeamSelectionOptions& beams,
                          int trials, double window_s);

}  // namespace cairn::bench
