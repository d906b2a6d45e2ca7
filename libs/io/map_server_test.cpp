#include "io/map_server.h"

#include <filesystem>
#include <fstream>

#include "testing/catch.h"

namespace cairn::io {

TEST_CASE("a map written as PGM+YAML reads back cell for cell, in map_server's trinary values") {
  const auto dir = std::filesystem::temp_directory_path() / "cairn_map_server_test";
  std::filesystem::create_directories(dir);
  MapServerGrid grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.05;
  grid.origin_x_m = -12.345678;
  grid.origin_y_m = 3.25;
  grid.cells = {-1, 0, 100, 80, 10, 50};  // row 0 (bottom) then row 1
  const std::string yaml = (dir / "map.yaml").string();
  writeMapServer(yaml, grid);
  const MapServerGrid back = readMapServer(yaml);
  CHECK(back.width == 3);
  CHECK(back.height == 2);
  CHECK(back.resolution_m == Approx(0.05));
  CHECK(back.origin_x_m == Approx(-12.345678).margin(1e-9));
  CHECK(back.origin_y_m == Approx(3.25));
  CHECK(back.cells == std::vector<int8_t>{-1, 0, 100, 100, 0, -1});
  std::ifstream pgm(dir / "map.pgm", std::ios::binary);
  std::string magic;
  pgm >> magic;
  CHECK(magic == "P5");
  std::filesystem::remove_all(dir);
}

TEST_CASE("writing a grid whose cells do not match its size is refused") {
  MapServerGrid grid;
  grid.width = 2;
  grid.height = 2;
  grid.cells = {0, 0, 0};
  CHECK_THROWS_WITH(writeMapServer("/tmp/cairn_bad_map.yaml", grid), Catch::Contains("not width x height"));
}

}  // namespace cairn::io
