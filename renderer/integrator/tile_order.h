// The order in which a render starts its tiles (render.tile_order): a permutation of a
// TileGrid's scanline numbers, position 0 first. It never changes the image (every random
// number is keyed by pixel), only when each tile is rendered, and so how the work balances at
// the end and what a user sees first.
//  - Scanline: row by row from the top-left.
//  - Spiral: by distance from the window's centre (Chebyshev rings, each ring clockwise from
//    its top-left corner): the centre, where the subject usually is, comes first.
//  - Morton: the Z-order curve over (column, row): neighbouring tiles close in time (cache).
//  - Hilbert: the Hilbert curve, whose consecutive tiles always share an edge.
//  - CostFirst: largest estimated cost first (cost[i] for tile i, e.g. from a cheap pre-pass),
//    so the expensive tiles do not come last and leave the other threads idle (LPT rule).
#pragma once

#include <cstdint>
#include <vector>

#include "integrator/tile_grid.h"
#include "scene/render_scene.h"

namespace penumbra {

// The permutation; `cost` is read only for CostFirst (one value per tile; ties keep scanline order).
std::vector<uint32_t> orderTiles(const TileGrid& grid, TileOrder order, const std::vector<double>& cost = {});

}  // namespace penumbra
