#include "localization/localization_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/map_server.h"
#include "mapping/map_state.h"

namespace cairn::localization {

bool LocalizationMap::isFreeAt(double x_m, double y_m) const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return false;
  const Eigen::Array2i cell = cellOf(x_m, y_m);
  return free(cell.x(), cell.y());
}

namespace {

// A map a robot can localize on: a valid grid, not empty, with a free cell.
bool usable(const LocalizationMap& map, std::string* error) {
  if (map.empty()) {
    *error = "the map is empty";
    return false;
  }
  if (!map.isValid(error)) return false;
  if (std::find(map.cells.begin(), map.cells.end(), 0) == map.cells.end()) {
    *error = "the map has no free cell";
    return false;
  }
  return true;
}

// The map the mapper's --map-out would have written from this state, as read back from it.
LocalizationMap fromMapState(const std::string& path) {
  return fromOccupancyPercent(mapping::renderMapState(mapping::loadMapState(path)));
}

LocalizationMap fromMapServer(const std::string& path) { return {io::readMapServer(path)}; }

}  // namespace

MapLoadResult loadMap(const std::string& path) {
  MapLoadResult result;
  try {
    LocalizationMap map = mapping::isMapStateFile(path) ? fromMapState(path) : fromMapServer(path);
    std::string error;
    if (!usable(map, &error)) {
      result.error = path + ": " + error;
      return result;
    }
    result.map = std::move(map);
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

LocalizationMap fromOccupancyPercent(const core::GridMap& grid, int occupied_percent, int free_percent) {
  LocalizationMap map{{grid.width, grid.height, grid.resolution_m, grid.origin_x_m, grid.origin_y_m, {}}};
  map.cells.reserve(grid.cells.size());
  for (int8_t c : grid.cells) {
    if (c < 0) map.cells.push_back(-1);
    else if (c >= occupied_percent) map.cells.push_back(100);
    else if (c <= free_percent) map.cells.push_back(0);
    else map.cells.push_back(-1);
  }
  return map;
}

void writeMapServer(const std::string& yaml_path, const LocalizationMap& map) {
  const std::filesystem::path yaml(yaml_path);
  std::filesystem::path pgm = yaml;
  pgm.replace_extension(".pgm");
  std::ofstream image(pgm, std::ios::binary);
  if (!image) throw std::runtime_error(pgm.string() + ": cannot write map image");
  image << "P5\n" << map.width << " " << map.height << "\n255\n";
  // map_server's convention (negate 0): 254 free, 0 occupied, 205 unknown; top row first.
  for (int y = map.height - 1; y >= 0; --y) {
    for (int x = 0; x < map.width; ++x) {
      const int8_t c = map.at(x, y);
      image.put(static_cast<char>(c < 0 ? 205 : (c >= 50 ? 0 : 254)));
    }
  }
  std::ofstream out(yaml);
  if (!out) throw std::runtime_error(yaml_path + ": cannot write map yaml");
  out.precision(10);
  out << "image: " << pgm.filename().string() << "\nresolution: " << map.resolution_m << "\norigin: ["
      << map.origin_x_m << ", " << map.origin_y_m << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.15\n";
  if (!out || !image) throw std::runtime_error(yaml_path + ": write failed");
}

}  // namespace cairn::localization
