#include "planner_messages.h"

#include "testing/catch.h"

namespace cairn::planner {
namespace {

planning::OccupancyGrid smallGrid() {
  planning::OccupancyGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.5;
  grid.origin_x_m = -1.0;
  grid.cells = {0, 100, -1, 50, 0, 0};
  return grid;
}

}  // namespace

TEST_CASE("occupancy grids round-trip raw and zlib-compressed") {
  for (const bool compress : {false, true}) {
    const cairn::occupancy_grid_t msg = toMsg(7, smallGrid(), compress);
    CHECK(msg.compression == (compress ? 1 : 0));
    planning::OccupancyGrid grid;
    std::string error;
    REQUIRE(fromMsg(msg, &grid, &error));
    CHECK(grid.cells == smallGrid().cells);
    CHECK(grid.width == 3);
    CHECK(grid.origin_x_m == -1.0);
  }
}

TEST_CASE("damaged, rotated or mis-sized grid messages are refused with a reason") {
  planning::OccupancyGrid grid;
  std::string error;
  cairn::occupancy_grid_t msg = toMsg(7, smallGrid(), true);
  msg.data[2] ^= 0xff;
  CHECK_FALSE(fromMsg(msg, &grid, &error));
  CHECK_FALSE(error.empty());
  msg = toMsg(7, smallGrid(), false);
  msg.width = 4;
  CHECK_FALSE(fromMsg(msg, &grid, &error));
  msg = toMsg(7, smallGrid(), false);
  msg.origin_yaw_rad = 0.3;
  CHECK_FALSE(fromMsg(msg, &grid, &error));
  msg = toMsg(7, smallGrid(), false);
  msg.compression = 5;
  CHECK_FALSE(fromMsg(msg, &grid, &error));
  msg = toMsg(7, smallGrid(), false);
  msg.num_bytes = 2;
  CHECK_FALSE(fromMsg(msg, &grid, &error));
  msg = toMsg(7, smallGrid(), false);
  msg.data[0] = 120;  // not an occupancy value
  CHECK_FALSE(fromMsg(msg, &grid, &error));
}

TEST_CASE("paths carry headings along their segments, status carries every field") {
  const cairn::path_t path = toMsg(5, {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, "map");
  REQUIRE(path.num_poses == 3);
  CHECK(path.poses[0].yaw_rad == Approx(0.0));
  CHECK(path.poses[1].yaw_rad == Approx(1.5707963));
  CHECK(path.poses[2].yaw_rad == Approx(1.5707963));
  planning::NavigatorStatus status;
  status.state = "no_path";
  status.reason = "retry: no_path";
  status.replans = 3;
  status.active = true;
  const cairn::planner_status_t msg = toMsg(9, status);
  CHECK(msg.utime == 9);
  CHECK(msg.state == "no_path");
  CHECK(msg.reason == "retry: no_path");
  CHECK(msg.replans == 3);
  CHECK(msg.active);
}

}  // namespace cairn::planner
