#include "world_grid.h"

#include "planning/segment_raster.h"
#include "sim/world.h"

namespace cairn::planner_test {

planning::OccupancyGrid worldGrid(const std::string& segments_file, const Eigen::Vector2d& p_frame_world_origin,
                                  double resolution_m) {
  std::vector<planning::Segment2> segments;
  for (const sim::Segment& s : sim::loadSegmentFile(segments_file)) {
    if (s.glass) continue;  // a lidar-built map does not have it
    segments.emplace_back(s.a + p_frame_world_origin, s.b + p_frame_world_origin);
  }
  return planning::rasterizeSegments(segments, resolution_m, 0.5);
}

}  // namespace cairn::planner_test
