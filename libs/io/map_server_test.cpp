#include "io/map_server.h"

#include <filesystem>
#include <fstream>

#include "testing/catch.h"

namespace cairn::io {

TEST_CASE("a map written as PGM+YAML reads back cell for cell, in map_server's trinary values") {
  const auto dir = std::filesystem::temp_directory_path() / "cairn_map_server_test";
  std::filesystem::create_directories(dir);
  core::GridMap grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.05;
  grid.origin_x_m = -12.345678;
  grid.origin_y_m = 3.25;
  grid.cells = {-1, 0, 100, 80, 10, 50};  // row 0 (bottom) then row 1
  const std::string yaml = (dir / "map.yaml").string();
  writeMapServer(yaml, grid);
  const core::GridMap back = readMapServer(yaml);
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
  core::GridMap grid;
  grid.width = 2;
  grid.height = 2;
  grid.cells = {0, 0, 0};
  CHECK_THROWS_WITH(writeMapServer("/tmp/cairn_bad_map.yaml", grid), Catch::Contains("3 cells for 2 x 2"));
}

TEST_CASE("a map of a device, an endless header or more pixels than the image holds is refused at once") {
  const auto dir = std::filesystem::temp_directory_path() / "cairn_map_server_bad_test";
  std::filesystem::create_directories(dir);
  const auto yaml = [&](const std::string& name, const std::string& image) {
    std::ofstream((dir / (name + ".yaml")).string()) << "image: " << image << "\nresolution: 0.05\norigin: [0, 0, 0]\n";
    return (dir / (name + ".yaml")).string();
  };
  CHECK_THROWS_WITH(readMapServer("/dev/zero"), "/dev/zero: not a regular file");
  CHECK_THROWS_WITH(readMapServer(yaml("zero", "/dev/zero")), "/dev/zero: map image is not a regular file");
  std::ofstream((dir / "endless.pgm").string(), std::ios::binary) << std::string(1 << 20, 'P');
  CHECK_THROWS_WITH(readMapServer(yaml("endless", "endless.pgm")), Catch::Contains("not a PGM image"));
  std::ofstream((dir / "claims.pgm").string(), std::ios::binary) << "P5\n10000 10000\n255\n" << std::string(100, '\xfe');
  CHECK_THROWS_WITH(readMapServer(yaml("claims", "claims.pgm")), Catch::Contains("claims.pgm: PGM pixel data is truncated"));
  std::ofstream((dir / "ascii.pgm").string()) << "P2\n# a comment\n3 1\n255\n0 254 205\n";
  CHECK(readMapServer(yaml("ascii", "ascii.pgm")).cells == std::vector<int8_t>{100, 0, -1});
  std::filesystem::remove_all(dir);
}

}  // namespace cairn::io
