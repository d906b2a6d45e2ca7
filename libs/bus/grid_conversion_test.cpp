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

}  // namespace cairn::bus
