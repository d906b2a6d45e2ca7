#include "mapping/submap.h"

#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("active submaps overlap, start and finish as Cartographer's do") {
  SubmapOptions options;
  options.num_range_data = 3;
  ActiveSubmaps active(options);
  RangeData scan;
  scan.returns = {{1.f, 0.f}};
  std::vector<std::vector<int>> ids;
  std::vector<bool> front_finished;
  for (int k = 0; k < 9; ++k) {
    scan.origin = {0.1f * k, 0.f};
    std::vector<int> inserted;
    for (const auto& submap : active.insert(scan)) inserted.push_back(submap->id());
    ids.push_back(inserted);
    front_finished.push_back(active.submaps().front()->finished());
  }
  CHECK(ids[0] == std::vector<int>{0});
  CHECK(ids[2] == std::vector<int>{0});
  CHECK(ids[3] == std::vector<int>{0, 1});
  CHECK(ids[5] == std::vector<int>{0, 1});
  CHECK(front_finished[5]);  // submap 0 has 6 = 2 * 3 scans
  CHECK(ids[6] == std::vector<int>{1, 2});
  CHECK(ids[8] == std::vector<int>{1, 2});
  CHECK(front_finished[8]);
  CHECK(active.submaps().front()->numRangeData() == 6);
  CHECK(active.submaps().back()->T_local_submap().isApprox(Pose2(0.6, 0.0, 0.0), 1e-6));
}

TEST_CASE("a submap stores scans in its own frame") {
  Submap submap(0, Pose2(10.0, 5.0, 0.0), ProbabilityGridOptions{});
  RangeData scan;
  scan.origin = {10.f, 5.f};
  scan.returns = {{11.f, 5.f}};
  submap.insert(scan, true);
  const ProbabilityGrid& grid = submap.grid();
  CHECK(grid.probability(grid.cellIndex({1.01f, 0.01f})) > 0.5f);
  CHECK(submap.numRangeData() == 1);
}

}  // namespace cairn::mapping
