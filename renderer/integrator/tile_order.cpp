#include "integrator/tile_order.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>

#include "core/check.h"

namespace penumbra {

namespace {

// Interleaves the bits of x (even positions) and y (odd positions).
uint64_t mortonCode(uint32_t x, uint32_t y) {
    auto spread = [](uint64_t v) {
        v &= 0xffffffffull;
        v = (v | (v << 16)) & 0x0000ffff0000ffffull;
        v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
        v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
        v = (v | (v << 2)) & 0x3333333333333333ull;
        v = (v | (v << 1)) & 0x5555555555555555ull;
        return v;
    };
    return spread(x) | (spread(y) << 1);
}

// Position of (x, y) along the Hilbert curve over a side × side square, side a power of two
// (the classic xy2d of Hilbert's construction: quadrant by quadrant, rotating as it goes).
uint64_t hilbertIndex(uint32_t side, uint32_t x, uint32_t y) {
    uint64_t d = 0;
    for (uint32_t s = side / 2; s > 0; s /= 2) {
        const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
        d += uint64_t(s) * s * ((3 * rx) ^ ry);
        if (ry == 0) {  // rotate the quadrant so the curve enters and leaves where the next one needs
            if (rx == 1) {
                x = side - 1 - x;
                y = side - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

// Spiral key: the ring (Chebyshev distance of the tile from the centre tile), then the angle-like
// position along the ring, clockwise from its top-left corner.
uint64_t spiralKey(const TileGrid& g, uint32_t tile) {
    // Twice the coordinates, so an even count's centre (between two tiles) is an integer.
    const int cx = g.columns - 1, cy = g.rows - 1;
    const int dx = 2 * g.column(tile) - cx, dy = 2 * g.row(tile) - cy;
    const int ring = std::max(std::abs(dx), std::abs(dy));
    // Walk the square of half-side `ring` clockwise from (-ring, -ring): top edge, right, bottom, left.
    int along;
    if (dy == -ring) along = dx + ring;
    else if (dx == ring) along = 2 * ring + (dy + ring);
    else if (dy == ring) along = 4 * ring + (ring - dx);
    else along = 6 * ring + (ring - dy);
    return uint64_t(ring) << 32 | uint32_t(along);
}

}  // namespace

std::vector<uint32_t> orderTiles(const TileGrid& grid, TileOrder order, const std::vector<double>& cost) {
    std::vector<uint32_t> tiles(grid.count());
    std::iota(tiles.begin(), tiles.end(), 0u);
    auto byKey = [&](auto key) {
        std::vector<uint64_t> keys(tiles.size());
        for (uint32_t t : tiles) keys[t] = key(t);
        std::stable_sort(tiles.begin(), tiles.end(), [&](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
    };
    switch (order) {
        case TileOrder::Scanline: break;
        case TileOrder::Spiral: byKey([&](uint32_t t) { return spiralKey(grid, t); }); break;
        case TileOrder::Morton:
            byKey([&](uint32_t t) { return mortonCode(uint32_t(grid.column(t)), uint32_t(grid.row(t))); });
            break;
        case TileOrder::Hilbert: {
            uint32_t side = 1;
            while (side < uint32_t(std::max(grid.columns, grid.rows))) side *= 2;
            byKey([&](uint32_t t) { return hilbertIndex(side, uint32_t(grid.column(t)), uint32_t(grid.row(t))); });
            break;
        }
        case TileOrder::CostFirst:
            CHECK_EQ(cost.size(), tiles.size());
            std::stable_sort(tiles.begin(), tiles.end(), [&](uint32_t a, uint32_t b) { return cost[a] > cost[b]; });
            break;
    }
    return tiles;
}

}  // namespace penumbra
