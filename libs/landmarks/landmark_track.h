#pragma once

// The bookkeeping every landmark of a filter carries: how often it was seen, how often it
// should have been seen and was not, and the id of the observation that created it.

#include <cstdint>

#include "landmarks/landmark_slam.h"

namespace cairn::landmarks {

struct LandmarkTrack {
  int64_t id = 0;
  int64_t known_id = -1;
  int observations = 1;
  int misses = 0;

  void seen(int64_t observation_id, UpdateSummary* summary) {
    ++observations;
    misses = 0;
    if (observation_id < 0 || known_id < 0) return;
    if (observation_id == known_id) ++summary->agree;
    else ++summary->disagree;
  }
  // A landmark that lay where the sensor looked but was not seen.
  void missed() { ++misses; }
  bool prune(const PruningOptions& options) const {
    return observations < options.confirm_observations && misses >= options.max_misses;
  }
};

}  // namespace cairn::landmarks
