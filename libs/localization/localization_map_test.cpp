#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "io/map_server.h"
#include "localization/localization_map.h"
#include "localization/testing_map.h"
#include "mapping/map_state.h"
#include "mapping/testing_world.h"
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

TEST_CASE("a mapper state loads as the same map as the mapper's PGM+YAML export") {
  mapping::GraphSlamOptions options;
  options.local_slam.submaps.num_range_data = 20;
  options.pose_graph.run_in_background = false;
  mapping::GraphSlam slam(options);
  const auto world = mapping::testing::makeLoopWorld();
  const auto truth = mapping::testing::loopTrajectory(0.3, 4.0);
  for (size_t k = 0; k < 60; ++k) {
    const Utime utime = 1'000'000 + static_cast<Utime>(k) * 100'000;
    slam.addOdometry(utime, truth[k]);
    slam.addScan(utime, mapping::testing::simulateScan(world, truth[k], {180, 12.0}));
  }
  slam.finish();
  const std::string dir = tempDir();
  mapping::saveMapState(dir + "/loop.state", slam.captureState());
  // What cairn-mapper --map-out writes.
  const mapping::OccupancyGrid grid = slam.occupancyGrid();
  io::writeMapServer(dir + "/loop.yaml", grid);

  const MapLoadResult from_state = loadMap(dir + "/loop.state");
  const MapLoadResult from_yaml = loadMap(dir + "/loop.yaml");
  REQUIRE(from_state.map);
  REQUIRE(from_yaml.map);
  CHECK(from_state.map->width == from_yaml.map->width);
  CHECK(from_state.map->height == from_yaml.map->height);
  CHECK(from_state.map->resolution_m == Approx(from_yaml.map->resolution_m));
  CHECK(from_state.map->origin_x_m == Approx(from_yaml.map->origin_x_m).margin(1e-9));
  CHECK(from_state.map->origin_y_m == Approx(from_yaml.map->origin_y_m).margin(1e-9));
  CHECK(from_state.map->cells == from_yaml.map->cells);
  CHECK(std::count(from_state.map->cells.begin(), from_state.map->cells.end(), 100) > 100);

  // A damaged state comes back with the file and the reason.
  std::string bytes;
  {
    std::ifstream in(dir + "/loop.state", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir + "/cut.state", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const MapLoadResult cut = loadMap(dir + "/cut.state");
  CHECK_FALSE(cut.map);
  CHECK(cut.error.find("cut.state: ") != std::string::npos);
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
