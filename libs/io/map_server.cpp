#include "io/map_server.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/options.h"

namespace cairn::io {
namespace {

constexpr size_t kMaxMapYamlBytes = 1 << 20;

struct Pgm {
  int width = 0, height = 0, max_value = 0;
  std::vector<int> pixels;  // row-major, top row first, as stored
};

// The next header token, skipping whitespace and '#' comments; "" at the end of the file
// or past kMaxHeaderBytes (a header is a few dozen bytes: no input makes this grow).
constexpr std::streamoff kMaxHeaderBytes = 4096;
std::string token(std::istream& in) {
  std::string t;
  while (in && in.tellg() < kMaxHeaderBytes) {
    const int c = in.get();
    if (c == std::char_traits<char>::eof()) break;
    if (c == '#' && t.empty()) {
      in.ignore(kMaxHeaderBytes, '\n');
    } else if (std::isspace(c)) {
      if (!t.empty()) {
        in.unget();
        return t;
      }
    } else {
      t.push_back(static_cast<char>(c));
    }
  }
  return in.tellg() < kMaxHeaderBytes ? t : "";
}

Pgm readPgm(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw std::runtime_error(path + (std::filesystem::exists(path, error) ? ": map image is not a regular file"
                                                                          : ": cannot open map image"));
  }
  const auto file_bytes = static_cast<std::streamoff>(std::filesystem::file_size(path, error));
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
  const int bytes = magic == "P5" && pgm.max_value > 255 ? 2 : 1;
  // P5 holds `bytes` per pixel, P2 at least one character: a header claiming more pixels than
  // the file can hold is refused before anything is allocated for them.
  if (static_cast<double>(file_bytes - in.tellg()) < static_cast<double>(n) * bytes) {
    throw std::runtime_error(path + ": PGM pixel data is truncated");
  }
  pgm.pixels.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after the header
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

core::GridMap readMapServer(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = options::parseYaml(options::readFile(yaml_path, kMaxMapYamlBytes), yaml_path);
  } catch (const options::Error& e) {
    throw std::runtime_error(e.what());
  }
  core::GridMap grid;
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
    throw std::runtime_error(yaml_path + ": map YAML needs image, resolution and origin: " + e.what());
  }
  if (!(grid.resolution_m > 0.0)) throw std::runtime_error(yaml_path + ": resolution must be positive");
  const std::filesystem::path image_path =
      std::filesystem::path(yaml_path).parent_path() / image;  // an absolute image path replaces the folder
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
      grid.cells[static_cast<size_t>((pgm.height - 1 - row) * pgm.width + col)] = cell;  // top row last
    }
  }
  return grid;
}

void writeMapServer(const std::string& yaml_path, const core::GridMap& grid) {
  std::string error;
  if (!grid.isValid(&error)) throw std::runtime_error(yaml_path + ": " + error);
  const std::filesystem::path yaml(yaml_path);
  const std::filesystem::path pgm_path = std::filesystem::path(yaml).replace_extension(".pgm");
  std::ofstream pgm(pgm_path, std::ios::binary);
  pgm << "P5\n# cairn map\n" << grid.width << " " << grid.height << "\n255\n";
  std::vector<unsigned char> row(static_cast<size_t>(grid.width));
  for (int y = grid.height - 1; y >= 0; --y) {  // the image's top row is the grid's last
    for (int x = 0; x < grid.width; ++x) {
      const int8_t cell = grid.cells[static_cast<size_t>(y) * grid.width + x];
      row[static_cast<size_t>(x)] = cell < 0 ? 205 : (cell >= 65 ? 0 : (cell <= 19 ? 254 : 205));
    }
    pgm.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
  if (!pgm) throw std::runtime_error(pgm_path.string() + ": cannot write");
  std::ofstream out(yaml);
  out.precision(12);
  out << "image: " << pgm_path.filename().string() << "\nresolution: " << grid.resolution_m << "\norigin: ["
      << grid.origin_x_m << ", " << grid.origin_y_m << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!out) throw std::runtime_error(yaml_path + ": cannot write");
}

}  // namespace cairn::io
