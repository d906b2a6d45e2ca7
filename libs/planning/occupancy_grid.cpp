#include "planning/occupancy_grid.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace cairn::planning {
namespace {

struct Pgm {
  int width = 0, height = 0, max_value = 0;
  std::vector<int> pixels;  // row 0 at the top, as stored
};

// Next header token, skipping '#' comments.
std::string token(std::istream& in) {
  std::string word;
  while (in >> word) {
    if (word[0] != '#') return word;
    std::string rest;
    std::getline(in, rest);
  }
  return word;
}

Pgm readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  Pgm pgm;
  const std::string magic = token(in);
  if (magic != "P5" && magic != "P2") throw std::runtime_error(path + ": not a PGM (P5 or P2)");
  try {
    pgm.width = std::stoi(token(in));
    pgm.height = std::stoi(token(in));
    pgm.max_value = std::stoi(token(in));
  } catch (const std::exception&) {
    throw std::runtime_error(path + ": bad PGM header");
  }
  if (pgm.width <= 0 || pgm.height <= 0 || pgm.max_value <= 0 || pgm.max_value > 255) {
    throw std::runtime_error(path + ": unsupported PGM size or depth");
  }
  const size_t n = static_cast<size_t>(pgm.width) * static_cast<size_t>(pgm.height);
  pgm.pixels.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after the header
    std::vector<unsigned char> bytes(n);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n))) {
      throw std::runtime_error(path + ": truncated PGM data");
    }
    for (size_t i = 0; i < n; ++i) pgm.pixels[i] = bytes[i];
  } else {
    for (size_t i = 0; i < n; ++i) {
      if (!(in >> pgm.pixels[i])) throw std::runtime_error(path + ": truncated PGM data");
    }
  }
  return pgm;
}

}  // namespace

bool OccupancyGrid::isValid(std::string* error) const {
  if (width < 0 || height < 0) {
    *error = "negative size";
    return false;
  }
  if (cells.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    *error = "cell count does not match width * height";
    return false;
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m) || !std::isfinite(origin_x_m) || !std::isfinite(origin_y_m)) {
    *error = "resolution or origin not finite and positive";
    return false;
  }
  for (const int8_t c : cells) {
    if (c < -1 || c > 100) {
      *error = "cell value outside -1..100";
      return false;
    }
  }
  return true;
}

OccupancyGrid loadMapFile(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": " + e.what());
  }
  OccupancyGrid grid;
  double occupied = 0.65, free = 0.196;
  bool negate = false;
  std::string image;
  try {
    image = yaml["image"].as<std::string>();
    grid.resolution_m = yaml["resolution"].as<double>();
    grid.origin_x_m = yaml["origin"][0].as<double>();
    grid.origin_y_m = yaml["origin"][1].as<double>();
    if (yaml["occupied_thresh"]) occupied = yaml["occupied_thresh"].as<double>();
    if (yaml["free_thresh"]) free = yaml["free_thresh"].as<double>();
    if (yaml["negate"]) negate = yaml["negate"].as<int>() != 0;
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": missing or bad key (image, resolution, origin): " + e.what());
  }
  const std::filesystem::path image_path = std::filesystem::path(yaml_path).parent_path() / image;
  const Pgm pgm = readPgm(image_path.string());
  grid.width = pgm.width;
  grid.height = pgm.height;
  grid.cells.resize(pgm.pixels.size());
  for (int row = 0; row < pgm.height; ++row) {
    for (int col = 0; col < pgm.width; ++col) {
      const double value = static_cast<double>(pgm.pixels[static_cast<size_t>(row * pgm.width + col)]) / pgm.max_value;
      const double p = negate ? value : 1.0 - value;  // dark pixels are occupied
      int8_t cell = -1;
      if (p > occupied) cell = 100;
      else if (p < free) cell = 0;
      // The image's top row is the map's last row.
      grid.cells[static_cast<size_t>((pgm.height - 1 - row) * pgm.width + col)] = cell;
    }
  }
  std::string error;
  if (!grid.isValid(&error)) throw std::runtime_error(yaml_path + ": " + error);
  return grid;
}

}  // namespace cairn::planning
