#include "planning/occupancy_grid.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("occupancy grids with inconsistent sizes or values are invalid") {
  OccupancyGrid grid;
  std::string error;
  CHECK(grid.isValid(&error));  // empty is valid
  grid.width = 2;
  grid.height = 2;
  grid.cells = {0, 0, 0};
  CHECK_FALSE(grid.isValid(&error));
  grid.cells = {0, 0, 0, 101};
  CHECK_FALSE(grid.isValid(&error));
  grid.cells = {0, -1, 100, 50};
  CHECK(grid.isValid(&error));
  grid.resolution_m = std::nan("");
  CHECK_FALSE(grid.isValid(&error));
}

TEST_CASE("a map_server PGM+YAML loads with row 0 at the bottom") {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_planning_map_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // 3 x 2 image: top row black (occupied), white (free), mid grey (unknown).
  std::ofstream(dir / "map.pgm", std::ios::binary) << "P5\n# comment\n3 2\n255\n"
                                                   << std::string("\x00\xff\xcd", 3) << std::string("\xff\xff\xff", 3);
  std::ofstream(dir / "map.yaml") << "image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const OccupancyGrid grid = loadMapFile((dir / "map.yaml").string());
  CHECK(grid.width == 3);
  CHECK(grid.height == 2);
  CHECK(grid.resolution_m == 0.5);
  CHECK(grid.origin_x_m == -1.0);
  CHECK(grid.cells == std::vector<int8_t>{0, 0, 0, 100, 0, -1});
  std::ofstream(dir / "bad.yaml") << "image: missing.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n";
  CHECK_THROWS_AS(loadMapFile((dir / "bad.yaml").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn::planning
