#include "bus/grid_conversion.h"

#include <zlib.h>

#include <algorithm>

namespace cairn::bus {

cairn::occupancy_grid_t toGridMsg(const GridHeader& header, const std::vector<int8_t>& cells, bool compress) {
  cairn::occupancy_grid_t msg;
  msg.utime = header.utime;
  msg.frame_id = header.frame_id;
  msg.resolution_m = static_cast<float>(header.resolution_m);
  msg.width = header.width;
  msg.height = header.height;
  msg.origin_x_m = header.origin_x_m;
  msg.origin_y_m = header.origin_y_m;
  msg.origin_yaw_rad = header.origin_yaw_rad;
  msg.compression = compress ? 1 : 0;
  const auto* bytes = reinterpret_cast<const Bytef*>(cells.data());
  if (compress) {
    uLongf size = compressBound(static_cast<uLong>(cells.size()));
    msg.data.resize(size);
    compress2(msg.data.data(), &size, bytes, static_cast<uLong>(cells.size()), Z_BEST_SPEED);
    msg.data.resize(size);
  } else {
    msg.data.assign(bytes, bytes + cells.size());
  }
  msg.num_bytes = static_cast<int32_t>(msg.data.size());
  return msg;
}

cairn::occupancy_grid_t toGridMsg(Utime utime, const core::GridMap& grid, bool compress) {
  GridHeader header;
  header.utime = utime;
  header.resolution_m = grid.resolution_m;
  header.origin_x_m = grid.origin_x_m;
  header.origin_y_m = grid.origin_y_m;
  header.width = grid.width;
  header.height = grid.height;
  return toGridMsg(header, grid.cells, compress);
}

bool gridCells(const cairn::occupancy_grid_t& msg, std::vector<int8_t>* cells, std::string* error) {
  if (msg.width < 0 || msg.height < 0 || msg.num_bytes != static_cast<int32_t>(msg.data.size())) {
    *error = "bad size fields";
    return false;
  }
  if (msg.compression != 0 && msg.compression != 1) {
    *error = "unknown compression " + std::to_string(msg.compression);
    return false;
  }
  const size_t n = static_cast<size_t>(msg.width) * static_cast<size_t>(msg.height);
  if (n > 500'000'000) {
    *error = "grid too large";
    return false;
  }
  // Checked before the cells are allocated, so that a message of a few bytes claiming a
  // huge grid costs nothing: raw cells must all be there, and deflate cannot inflate by
  // more than 1032:1 (zlib's limit), so the zlib data must be large enough for n cells.
  if (msg.compression == 0 && msg.data.size() != n) {
    *error = "cell count does not match width * height";
    return false;
  }
  if (msg.compression == 1 && n / 1032 > msg.data.size()) {
    *error = "zlib data of " + std::to_string(msg.data.size()) + " bytes cannot inflate to width * height = " +
             std::to_string(n) + " cells";
    return false;
  }
  cells->assign(n, -1);
  if (msg.compression == 0) {
    std::copy(msg.data.begin(), msg.data.end(), reinterpret_cast<uint8_t*>(cells->data()));
    return true;
  }
  uLongf size = static_cast<uLongf>(n);
  if (n > 0 && (uncompress(reinterpret_cast<Bytef*>(cells->data()), &size, msg.data.data(),
                           static_cast<uLong>(msg.data.size())) != Z_OK ||
                size != n)) {
    *error = "zlib data does not inflate to width * height cells";
    return false;
  }
  return true;
}

}  // namespace cairn::bus
