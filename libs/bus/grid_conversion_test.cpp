#include "bus/grid_conversion.h"

#include "testing/catch.h"

namespace cairn::bus {

TEST_CASE("grid cells survive the message, compressed or not, and bad data is refused") {
  GridHeader header;
  header.width = 30;
  header.height = 20;
  std::vector<int8_t> cells(600, -1);
  cells[7] = 100;
  cells[599] = 0;
  for (bool compress : {true, false}) {
    const auto msg = toGridMsg(header, cells, compress);
    std::vector<int8_t> back;
    std::string error;
    REQUIRE(gridCells(msg, &back, &error));
    CHECK(back == cells);
  }
  auto msg = toGridMsg(header, cells, true);
  std::vector<int8_t> back;
  std::string error;
  msg.data[msg.data.size() / 2] ^= 0xff;
  CHECK_FALSE(gridCells(msg, &back, &error));
  msg = toGridMsg(header, cells, false);
  msg.width = 31;
  CHECK_FALSE(gridCells(msg, &back, &error));
  CHECK(error == "cell count does not match width * height");
  msg.compression = 7;
  CHECK_FALSE(gridCells(msg, &back, &error));
}

TEST_CASE("the stack's grid goes out with its geometry and cells") {
  core::GridMap grid;
  grid.width = 3;
  grid.height = 2;
  grid.resolution_m = 0.1;
  grid.origin_x_m = -1.5;
  grid.origin_y_m = 2.0;
  grid.cells = {-1, 0, 100, 0, 0, -1};
  const auto msg = toGridMsg(42, grid);
  CHECK(msg.utime == 42);
  CHECK(msg.frame_id == "map");
  CHECK(msg.width == 3);
  CHECK(msg.height == 2);
  CHECK(msg.resolution_m == Approx(0.1));
  CHECK(msg.origin_x_m == -1.5);
  CHECK(msg.origin_y_m == 2.0);
  CHECK(msg.origin_yaw_rad == 0.0);
  std::vector<int8_t> back;
  std::string error;
  REQUIRE(gridCells(msg, &back, &error));
  CHECK(back == grid.cells);
}

TEST_CASE("a grid message of a few bytes claiming 4e8 cells is refused before the cells are allocated") {
  GridHeader header;
  header.width = 2000;
  header.height = 2000;
  // The most compressible grid there is (all unknown) still inflates within deflate's 1032:1.
  const std::vector<int8_t> unknown(4'000'000, -1);
  auto msg = toGridMsg(header, unknown, true);
  std::vector<int8_t> back;
  std::string error;
  REQUIRE(gridCells(msg, &back, &error));
  CHECK(back == unknown);

  back.clear();
  back.shrink_to_fit();
  for (int8_t compression : {1, 0, 2}) {  // 2: no such compression, refused before its size
    msg = toGridMsg(GridHeader{}, {}, compression == 1);
    msg.compression = compression;
    msg.width = 20'000;
    msg.height = 20'000;
    msg.data = {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01};
    msg.num_bytes = static_cast<int32_t>(msg.data.size());
    CHECK_FALSE(gridCells(msg, &back, &error));
    CHECK(back.capacity() == 0);
  }
}

}  // namespace cairn::bus
