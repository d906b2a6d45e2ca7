#include "map_tiles.h"

#include <algorithm>

namespace cairn::dashboard {

Tile MapTiles::extract(const std::vector<int8_t>& cells, int tx, int ty) const {
  Tile tile;
  tile.tx = tx;
  tile.ty = ty;
  const int x0 = tx * tile_size_, y0 = ty * tile_size_;
  tile.width = std::min(tile_size_, geometry_.width - x0);
  tile.height = std::min(tile_size_, geometry_.height - y0);
  tile.cells.reserve(static_cast<size_t>(tile.width * tile.height));
  for (int y = y0; y < y0 + tile.height; ++y) {
    const auto row = cells.begin() + static_cast<long>(y) * geometry_.width + x0;
    tile.cells.insert(tile.cells.end(), row, row + tile.width);
  }
  return tile;
}

std::vector<Tile> MapTiles::update(const GridGeometry& geometry, const std::vector<int8_t>& cells,
                                   bool* geometry_changed) {
  *geometry_changed = !(geometry == geometry_) || cells_.size() != cells.size();
  geometry_ = geometry;
  std::vector<Tile> changed;
  const int nx = (geometry.width + tile_size_ - 1) / tile_size_;
  const int ny = (geometry.height + tile_size_ - 1) / tile_size_;
  for (int ty = 0; ty < ny; ++ty) {
    for (int tx = 0; tx < nx; ++tx) {
      Tile tile = extract(cells, tx, ty);
      if (!*geometry_changed && tile.cells == extract(cells_, tx, ty).cells) continue;
      changed.push_back(std::move(tile));
    }
  }
  cells_ = cells;
  return changed;
}

}  // namespace cairn::dashboard
