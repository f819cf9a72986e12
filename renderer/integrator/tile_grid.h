// TileGrid: a film's data window cut into square tiles of `size` pixels (the last column and
// row narrower), numbered in scanline order: tile i is column i % columns, row i / columns,
// counted from the window's top-left corner. This numbering is the one the EXR's tile
// attributes and the checkpoints use (scenes/README.md).
#pragma once

#include <algorithm>
#include <cstddef>

#include "image/film.h"

namespace penumbra {

struct TileGrid {
    PixelBounds window;
    int size = 16;
    int columns = 0, rows = 0;

    TileGrid(const PixelBounds& w, int tileSize)
        : window(w), size(std::max(1, tileSize)),
          columns((std::max(0, w.width()) + size - 1) / size),
          rows((std::max(0, w.height()) + size - 1) / size) {}

    size_t count() const { return size_t(columns) * size_t(rows); }
    int column(size_t tile) const { return int(tile % size_t(columns)); }
    int row(size_t tile) const { return int(tile / size_t(columns)); }
    PixelBounds bounds(size_t tile) const {
        const int x0 = window.x0 + column(tile) * size, y0 = window.y0 + row(tile) * size;
        return {x0, std::min(x0 + size, window.x1), y0, std::min(y0 + size, window.y1)};
    }
};

}  // namespace penumbra
