#pragma once

#include <memory>
#include <vector>

#include "core/options.h"
#include "core/pose2.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// Cartographer's overlapping-submaps trimmer (OverlappingSubmapsTrimmer2D, used for pure
// localization and lifelong mapping): a robot that drives the same rooms again and again
// adds submaps over the same cells, so the graph, its node scans and its loop-closure grids
// grow with the time spent, not with the area mapped. Every min_added_submaps_count newly
// finished submaps, each map cell (at the submaps' resolution) credits only the
// fresh_submaps_count newest finished submaps that know it; a finished submap credited with
// less than min_covered_area_m2 is trimmed from the pose graph with its constraints and the
// nodes that are in no other submap. Cartographer's pure-localization defaults: 1, 2 m², 5.
// Off by default (configs/mapper.yaml): trimming forgets old evidence, which a one-pass
// benchmark log does not need; on in the deployment (configs/mapper/sim.yaml).
struct OverlappingSubmapsTrimmerOptions {
  bool enabled = false;
  int fresh_submaps_count = 1;
  double min_covered_area_m2 = 2.0;
  int min_added_submaps_count = 5;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("fresh_submaps_count", fresh_submaps_count, options::Range(1, 1000));
    v("min_covered_area_m2", min_covered_area_m2, options::Range(0.0, 1e6));
    v("min_added_submaps_count", min_added_submaps_count, options::Range(1, 1000000));
  }
};

// A finished submap the trimmer may weigh, placed at its optimised global pose.
struct PlacedSubmap {
  const Submap* submap;
  Pose2 T_global_submap;
};

// The ids of the submaps to trim: those credited, over all cells, with less than
// min_covered_area_m2 (the order of `submaps` does not matter; newer means a larger id).
// Cells are cells of a global grid of `resolution_m`; a submap's known cell counts at the
// global cell its centre falls in, once per submap.
std::vector<int> findSubmapsToTrim(const std::vector<PlacedSubmap>& submaps, const OverlappingSubmapsTrimmerOptions& options,
                                   double resolution_m);

// What a trimmed submap leaves behind: its id, frame and scan count with a 1 x 1 unknown
// grid, so that indices, the renderer and the state keep their shape while its cells are freed.
std::shared_ptr<const Submap> trimmedStub(const Submap& submap);

}  // namespace cairn::mapping
