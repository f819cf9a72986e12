// "film": image size and crop.
#include <cmath>

#include "scene/registry.h"
#include "scene/sections.h"

namespace penumbra {

const TypeSpec kFilmSpec{
    "section", "film", "image size and crop",
    {Param::integer("width").within(1, 1 << 16).byDefault(640).means("image width in pixels"),
     Param::integer("height").within(1, 1 << 16).byDefault(480).means("image height in pixels"),
     Param::custom("crop_window", "`[x0, x1, y0, y1]` in [0, 1]")
         .defaultIs("whole image")
         .means("render only this part of the frame, in NDC (x right, y down); the pixels whose centres it covers, "
                "as pbrt (`ceil(width·x0) … ceil(width·x1)`)"),
     Param::custom("pixel_bounds", "`[x0, x1, y0, y1]` integers")
         .defaultIs("whole image")
         .means("render only pixels x0 ≤ x < x1, y0 ≤ y < y1 (full-image coordinates)"),
     Param::custom("tile", "`[i, n]` integers, 0 ≤ i < n")
         .defaultIs("whole window")
         .means("render only tile i of n: the window (the image, or the crop above) cut into n bands of whole rows, "
                "band i being rows ⌊i·h/n⌋ … ⌊(i+1)·h/n⌋ − 1 of its h rows (`penumbra --tile i/n`); n ≤ h")},
    "Give at most one of `crop_window` and `pixel_bounds`. A crop keeps the full image as the EXR display window "
    "and writes the crop as its data window; its pixels are bit-identical to the same pixels of a full render. "
    "`penumbra merge` puts tiles (and crops) back together."};

void parseFilm(Params& film, FilmSettings& out) {
    out.width = int(film.integer("width"));
    out.height = int(film.integer("height"));
    const int w = out.width, h = out.height;
    out.window = {0, w, 0, h};
    const auto crop = film.value("crop_window");
    const auto bounds = film.value("pixel_bounds");
    if (crop && bounds) bounds->fail("give either crop_window or pixel_bounds, not both");
    auto fourNumbers = [](const JsonValue& v) {
        if (!v.isArray() || v.size() != 4) v.fail("expected [x0, x1, y0, y1], an array of 4 numbers, got " + v.brief());
        return std::vector<double>{v.at(0).number(), v.at(1).number(), v.at(2).number(), v.at(3).number()};
    };
    if (crop) {
        const std::vector<double> c = fourNumbers(*crop);
        if (!(0 <= c[0] && c[0] < c[1] && c[1] <= 1 && 0 <= c[2] && c[2] < c[3] && c[3] <= 1))
            crop->fail("expected [x0, x1, y0, y1] with 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
        // pbrt's rule: the pixels whose centres the crop window covers.
        out.window = {int(std::ceil(w * c[0])), int(std::ceil(w * c[1])), int(std::ceil(h * c[2])),
                      int(std::ceil(h * c[3]))};
        if (out.window.width() <= 0 || out.window.height() <= 0)
            crop->fail("the crop window covers no pixel centre at this resolution");
    }
    if (bounds) {
        const std::vector<double> b = fourNumbers(*bounds);
        for (double x : b)
            if (x != std::floor(x)) bounds->fail("pixel bounds must be whole numbers");
        if (!(0 <= b[0] && b[0] < b[1] && b[1] <= w && 0 <= b[2] && b[2] < b[3] && b[3] <= h))
            bounds->fail("expected [x0, x1, y0, y1] with 0 <= x0 < x1 <= " + std::to_string(w) +
                         " and 0 <= y0 < y1 <= " + std::to_string(h));
        out.window = {int(b[0]), int(b[1]), int(b[2]), int(b[3])};
    }
    if (const auto tile = film.value("tile")) {
        long long index = 0, count = 0;
        if (!tile->isArray() || tile->size() != 2 || !tile->at(0).integer(index) || !tile->at(1).integer(count))
            tile->fail("expected [i, n], two whole numbers, got " + tile->brief());
        const int rows = out.window.height();
        if (!(0 <= index && index < count && count <= rows))
            tile->fail("expected [i, n] with 0 <= i < n <= " + std::to_string(rows) +
                       " (the window's rows: a tile is at least one row)");
        out.tile = {int(index), int(count), out.window};
        out.window = tileOf(out.window, out.tile.index, out.tile.count);
    }
}

}  // namespace penumbra
