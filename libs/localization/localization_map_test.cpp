#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "localization/localization_map.h"
#include "localization/testing_map.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

std::string tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_loc_map_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST_CASE("a written map loads back cell for cell") {
  const LocalizationMap room = testing::makeRoom();
  const std::string yaml = tempDir() + "/room.yaml";
  writeMapServer(yaml, room);
  const MapLoadResult loaded = loadMap(yaml);
  REQUIRE(loaded.map);
  CHECK(loaded.error.empty());
  CHECK(loaded.map->width == room.width);
  CHECK(loaded.map->height == room.height);
  CHECK(loaded.map->resolution_m == Approx(room.resolution_m));
  CHECK(loaded.map->origin_x_m == Approx(room.origin_x_m));
  CHECK(loaded.map->cells == room.cells);
}

TEST_CASE("a map that does not load comes back with the reason, not an exception") {
  const std::string dir = tempDir();
  CHECK(loadMap(dir + "/absent.yaml").error.find("absent.yaml") != std::string::npos);
  std::ofstream(dir + "/bad.yaml") << "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const MapLoadResult missing = loadMap(dir + "/bad.yaml");
  CHECK_FALSE(missing.map);
  CHECK(missing.error.find("missing.pgm") != std::string::npos);
  std::ofstream(dir + "/walls.pgm", std::ios::binary) << "P5\n2 2\n255\n" << std::string(4, '\0');
  std::ofstream(dir + "/walls.yaml") << "image: walls.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const MapLoadResult walls = loadMap(dir + "/walls.yaml");
  CHECK_FALSE(walls.map);
  CHECK(walls.error.find("no free cell") != std::string::npos);
}

TEST_CASE("free space lookups reject NaN and points off the map") {
  const LocalizationMap room = testing::makeRoom();
  CHECK(room.isFreeAt(2.0, 2.0));
  CHECK_FALSE(room.isFreeAt(4.05, 2.0));  // the inner wall
  CHECK_FALSE(room.isFreeAt(-3.0, 2.0));
  CHECK_FALSE(room.isFreeAt(std::nan(""), 2.0));
}

}  // namespace
}  // namespace cairn::localization
