#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "sim/world.h"

namespace cairn::sim {
namespace {

struct Pgm {
  int width = 0, height = 0, max_value = 0;
  std::vector<int> pixels;  // row-major, top row first
};

// Reads the next header token, skipping whitespace and '#' comments.
std::string token(std::istream& in) {
  std::string t;
  while (in && t.empty()) {
    int c = in.peek();
    if (c == '#') {
      std::string comment;
      std::getline(in, comment);
    } else if (std::isspace(c)) {
      in.get();
    } else {
      in >> t;
    }
  }
  return t;
}

Pgm readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open map image");
  Pgm pgm;
  const std::string magic = token(in);
  if (magic != "P5" && magic != "P2") throw std::runtime_error(path + ": not a PGM image (magic '" + magic + "')");
  try {
    pgm.width = std::stoi(token(in));
    pgm.height = std::stoi(token(in));
    pgm.max_value = std::stoi(token(in));
  } catch (const std::exception&) {
    throw std::runtime_error(path + ": bad PGM header");
  }
  if (pgm.width <= 0 || pgm.height <= 0 || pgm.max_value <= 0 || pgm.max_value > 65535 ||
      static_cast<long>(pgm.width) * pgm.height > 100'000'000L) {
    throw std::runtime_error(path + ": bad PGM size or depth");
  }
  const size_t n = static_cast<size_t>(pgm.width) * static_cast<size_t>(pgm.height);
  pgm.pixels.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after the header
    const int bytes = pgm.max_value > 255 ? 2 : 1;
    std::vector<unsigned char> raw(n * static_cast<size_t>(bytes));
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()))) {
      throw std::runtime_error(path + ": PGM pixel data is truncated");
    }
    for (size_t i = 0; i < n; ++i) pgm.pixels[i] = bytes == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
  } else {
    for (size_t i = 0; i < n; ++i) {
      if (!(in >> pgm.pixels[i])) throw std::runtime_error(path + ": PGM pixel data is truncated");
    }
  }
  return pgm;
}

}  // namespace

std::unique_ptr<GridWorld> loadOccupancyMap(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": " + e.what());
  }
  std::string image;
  double resolution = 0, occupied_thresh = 0.65;
  std::vector<double> origin;
  int negate = 0;
  try {
    image = yaml["image"].as<std::string>();
    resolution = yaml["resolution"].as<double>();
    origin = yaml["origin"].as<std::vector<double>>();
    if (yaml["occupied_thresh"]) occupied_thresh = yaml["occupied_thresh"].as<double>();
    if (yaml["negate"]) negate = yaml["negate"].as<int>();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": map YAML needs image, resolution and origin: " + e.what());
  }
  if (resolution <= 0 || origin.size() < 2) throw std::runtime_error(yaml_path + ": bad resolution or origin");
  if (image.empty() || image.front() != '/') {
    const auto slash = yaml_path.rfind('/');
    image = (slash == std::string::npos ? "" : yaml_path.substr(0, slash + 1)) + image;
  }
  const Pgm pgm = readPgm(image);
  std::vector<bool> occupied(pgm.pixels.size());
  for (int row = 0; row < pgm.height; ++row) {
    for (int col = 0; col < pgm.width; ++col) {
      const double value = pgm.pixels[static_cast<size_t>(row * pgm.width + col)] / static_cast<double>(pgm.max_value);
      const double p_occupied = negate ? value : 1.0 - value;
      // Image row 0 is the top of the map; grid row 0 is the bottom.
      occupied[static_cast<size_t>((pgm.height - 1 - row) * pgm.width + col)] = p_occupied > occupied_thresh;
    }
  }
  return std::make_unique<GridWorld>(pgm.width, pgm.height, resolution, Eigen::Vector2d(origin[0], origin[1]),
                                     std::move(occupied));
}

}  // namespace cairn::sim
