// Tile orders (integrator/tile_order.h): each is a permutation of the tiles, and each has the
// shape its name promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "integrator/tile_order.h"

namespace penumbra {
namespace {

const TileOrder kOrders[] = {TileOrder::Scanline, TileOrder::Spiral, TileOrder::Morton, TileOrder::Hilbert,
                             TileOrder::CostFirst};

std::vector<double> someCosts(size_t n) {
    std::vector<double> cost(n);
    for (size_t i = 0; i < n; ++i) cost[i] = double((i * 7919) % 13);
    return cost;
}

TEST(TileOrder, EveryOrderIsAPermutation) {
    for (const PixelBounds window : {PixelBounds{0, 16, 0, 16}, PixelBounds{0, 100, 0, 37}, PixelBounds{3, 50, 7, 190},
                                     PixelBounds{0, 1, 0, 1}})
        for (int size : {1, 7, 16})
            for (TileOrder order : kOrders) {
                const TileGrid grid(window, size);
                std::vector<uint32_t> tiles = orderTiles(grid, order, someCosts(grid.count()));
                ASSERT_EQ(tiles.size(), grid.count());
                std::sort(tiles.begin(), tiles.end());
                for (size_t i = 0; i < tiles.size(); ++i) ASSERT_EQ(tiles[i], i) << int(order);
            }
}

TEST(TileOrder, GridCoversTheWindowExactlyOnce) {
    const TileGrid grid(PixelBounds{3, 50, 7, 40}, 16);
    EXPECT_EQ(grid.columns, 3);
    EXPECT_EQ(grid.rows, 3);
    std::vector<int> covered(size_t(47 * 33), 0);
    for (size_t t = 0; t < grid.count(); ++t) {
        const PixelBounds b = grid.bounds(t);
        for (int y = b.y0; y < b.y1; ++y)
            for (int x = b.x0; x < b.x1; ++x) ++covered[size_t((y - 7) * 47 + (x - 3))];
    }
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; }));
}

TEST(TileOrder, SpiralStartsAtTheCentreAndMovesOutRingByRing) {
    const TileGrid grid(PixelBounds{0, 7 * 16, 0, 5 * 16}, 16);  // 7 × 5 tiles, centre tile (3, 2)
    const std::vector<uint32_t> tiles = orderTiles(grid, TileOrder::Spiral);
    EXPECT_EQ(grid.column(tiles[0]), 3);
    EXPECT_EQ(grid.row(tiles[0]), 2);
    int previousRing = 0;
    for (uint32_t t : tiles) {
        const int ring = std::max(std::abs(grid.column(t) - 3), std::abs(grid.row(t) - 2));
        EXPECT_GE(ring, previousRing);
        previousRing = ring;
    }
}

TEST(TileOrder, HilbertStepsAreEdgeNeighbours) {
    const TileGrid grid(PixelBounds{0, 128, 0, 128}, 16);  // 8 × 8 tiles
    const std::vector<uint32_t> tiles = orderTiles(grid, TileOrder::Hilbert);
    EXPECT_EQ(tiles[0], 0u);
    for (size_t i = 1; i < tiles.size(); ++i)
        EXPECT_EQ(std::abs(grid.column(tiles[i]) - grid.column(tiles[i - 1])) +
                      std::abs(grid.row(tiles[i]) - grid.row(tiles[i - 1])),
                  1)
            << i;
}

TEST(TileOrder, MortonIsTheZCurve) {
    const TileGrid grid(PixelBounds{0, 4, 0, 4}, 1);  // 4 × 4 tiles, numbered row-major
    const std::vector<uint32_t> expected = {0, 1, 4, 5, 2, 3, 6, 7, 8, 9, 12, 13, 10, 11, 14, 15};
    EXPECT_EQ(orderTiles(grid, TileOrder::Morton), expected);
}

TEST(TileOrder, CostFirstIsDescendingWithTiesInScanlineOrder) {
    const TileGrid grid(PixelBounds{0, 5, 0, 1}, 1);
    const std::vector<uint32_t> expected = {3, 1, 4, 0, 2};
    EXPECT_EQ(orderTiles(grid, TileOrder::CostFirst, {1, 5, 1, 9, 5}), expected);
}

}  // namespace
}  // namespace penumbra
