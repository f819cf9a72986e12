#include "integrator/checkpoint.h"

#include <cstring>
#include <fstream>
#include <type_traits>

#include "core/error.h"
#include "core/file.h"
#include "image/aov.h"
#include "image/atomic_file.h"
#include "math/hash.h"

namespace penumbra {

namespace {

constexpr char kMagic[8] = {'P', 'N', 'M', 'B', 'C', 'K', 'P', '2'};

// Fixed-width values in the machine's byte order (x86-64, the only one Penumbra builds for, is
// little-endian).
class Bytes {
  public:
    template <typename T>
    void put(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        text_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void putString(const std::string& s) {
        put(uint32_t(s.size()));
        text_ += s;
    }
    std::string& text() { return text_; }

  private:
    std::string text_;
};

class Reader {
  public:
    Reader(const std::string& path, const std::string& text) : path_(path), text_(text) {}
    template <typename T>
    T get() {
        T v;
        need(sizeof v);
        std::memcpy(&v, text_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    std::string getString() {
        const uint32_t n = get<uint32_t>();
        need(n);
        std::string s = text_.substr(at_, n);
        at_ += n;
        return s;
    }

  private:
    void need(size_t n) const {
        if (text_.size() - at_ < n) throw Error(path_ + ": the checkpoint is truncated");
    }
    const std::string& path_;
    const std::string& text_;
    size_t at_ = sizeof kMagic;
};

// A pixel's channels in the order of image/aov.h's table, beauty first; only those the film holds.
template <typename Visit>
void visitChannels(FilmPixel& px, AovSet aovs, Visit visit) {
    visit(px.rgb.r), visit(px.rgb.g), visit(px.rgb.b), visit(px.alpha);
    if (hasAov(aovs, Aov::Depth)) visit(px.depth);
    if (hasAov(aovs, Aov::Normal)) visit(px.normal.x), visit(px.normal.y), visit(px.normal.z);
    if (hasAov(aovs, Aov::Albedo)) visit(px.albedo.r), visit(px.albedo.g), visit(px.albedo.b);
    if (hasAov(aovs, Aov::Samples)) visit(px.samples);
    if (hasAov(aovs, Aov::Spp)) visit(px.spp);
    if (hasAov(aovs, Aov::Error)) visit(px.error);
    if (hasAov(aovs, Aov::Cost)) visit(px.cost);
}

std::string aovList(AovSet aovs) {
    std::string out;
    for (const AovInfo& a : aovTable())
        if (hasAov(aovs, a.aov)) out += (out.empty() ? "" : ",") + std::string(a.name);
    return out.empty() ? "none" : out;
}

std::string boundsText(const PixelBounds& b) {
    return "[" + std::to_string(b.x0) + "," + std::to_string(b.x1) + ")x[" + std::to_string(b.y0) + "," +
           std::to_string(b.y1) + ")";
}

}  // namespace

std::string checkpointPathFor(const std::string& exrPath) { return exrPath + ".checkpoint"; }

std::string partialPathFor(const std::string& exrPath) {
    const size_t dot = exrPath.rfind('.'), slash = exrPath.find_last_of('/');
    const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    return hasExtension ? exrPath.substr(0, dot) + ".partial" + exrPath.substr(dot) : exrPath + ".partial";
}

void writeCheckpoint(const std::string& path, const RenderFingerprint& fingerprint, const Film& film,
                     const TileGrid& grid, const TileLog& log, OutputStage* stage) {
    Bytes b;
    b.text().append(kMagic, sizeof kMagic);
    b.put(uint32_t(fingerprint.size()));
    for (const auto& [name, hash] : fingerprint) {
        b.putString(name);
        b.put(hash);
    }
    const PixelBounds& w = film.dataWindow();
    for (int v : {film.fullWidth(), film.fullHeight(), w.x0, w.x1, w.y0, w.y1, grid.size}) b.put(int32_t(v));
    b.put(uint32_t(film.aovs()));
    b.put(uint64_t(film.layerFloats()));
    b.put(uint64_t(log.tiles.size()));
    for (const TileRecord& t : log.tiles) {
        b.put(uint8_t(t.done));
        for (uint64_t n : {t.rays.camera, t.rays.shadow, t.rays.reflection, t.rays.refraction}) b.put(n);
    }
    for (size_t t = 0; t < log.tiles.size(); ++t) {
        if (!log.tiles[t].done) continue;
        const PixelBounds tile = grid.bounds(t);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                FilmPixel px = film.pixel(x, y);
                visitChannels(px, film.aovs(), [&](float v) { b.put(v); });
                if (film.layerFloats() == 0) continue;
                const float* layers = film.layers(x, y);
                for (size_t k = 0; k < film.layerFloats(); ++k) b.put(layers[k]);
            }
    }
    b.put(hashBytes(b.text().data(), b.text().size()));
    writeFileAtomically(path, [&](std::ofstream& out) { out.write(b.text().data(), std::streamsize(b.text().size())); },
                        stage);
}

TileLog readCheckpoint(const std::string& path, const RenderFingerprint& fingerprint, Film& film, const TileGrid& grid) {
    const std::string text = readInputFile(path, "checkpoint");
    if (text.size() < sizeof kMagic + sizeof(uint64_t) || std::memcmp(text.data(), kMagic, sizeof kMagic) != 0)
        throw Error(path + ": not a Penumbra checkpoint");
    uint64_t stored;
    std::memcpy(&stored, text.data() + text.size() - sizeof stored, sizeof stored);
    if (stored != hashBytes(text.data(), text.size() - sizeof stored))
        throw Error(path + ": the checkpoint is damaged (its checksum does not match)");

    Reader r(path, text);
    const auto refuse = [&](const std::string& what) {
        throw Error(path + ": the checkpoint is of another render (" + what +
                    "); render without --resume to start again");
    };
    const uint32_t parts = r.get<uint32_t>();
    if (parts != fingerprint.size()) refuse("it was written by another version of Penumbra");
    for (const auto& [name, hash] : fingerprint) {
        const std::string storedName = r.getString();
        if (storedName != name) refuse("it was written by another version of Penumbra");
        if (r.get<uint64_t>() != hash) refuse("not the same " + name);
    }
    int32_t v[7];
    for (int32_t& x : v) x = r.get<int32_t>();
    const PixelBounds w = film.dataWindow(), storedWindow{v[2], v[3], v[4], v[5]};
    if (v[0] != film.fullWidth() || v[1] != film.fullHeight())
        refuse("image size " + std::to_string(v[0]) + "x" + std::to_string(v[1]) + ", now " +
               std::to_string(film.fullWidth()) + "x" + std::to_string(film.fullHeight()));
    if (!(storedWindow == w)) refuse("pixel bounds " + boundsText(storedWindow) + ", now " + boundsText(w));
    if (v[6] != grid.size) refuse("tile size " + std::to_string(v[6]) + ", now " + std::to_string(grid.size));
    const AovSet aovs = r.get<uint32_t>();
    if (aovs != film.aovs()) refuse("AOVs " + aovList(aovs) + ", now " + aovList(film.aovs()));
    // The scene's light groups size the per-group layers (and the scene file is fingerprinted).
    const uint64_t layerFloats = r.get<uint64_t>();
    if (layerFloats != film.layerFloats())
        refuse(std::to_string(layerFloats) + " compositing-layer floats per pixel, now " +
               std::to_string(film.layerFloats()));
    if (r.get<uint64_t>() != grid.count()) refuse("another tile count");

    TileLog log(grid.count());
    std::vector<float> layers(film.layerFloats());
    for (TileRecord& t : log.tiles) {
        t.done = r.get<uint8_t>() != 0;
        t.rays.camera = r.get<uint64_t>();
        t.rays.shadow = r.get<uint64_t>();
        t.rays.reflection = r.get<uint64_t>();
        t.rays.refraction = r.get<uint64_t>();
    }
    for (size_t t = 0; t < log.tiles.size(); ++t) {
        if (!log.tiles[t].done) continue;
        const PixelBounds tile = grid.bounds(t);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                FilmPixel px;
                visitChannels(px, aovs, [&](float& c) { c = r.get<float>(); });
                film.set(x, y, px);
                for (float& v : layers) v = r.get<float>();
                if (!layers.empty()) film.setLayers(x, y, layers.data());
            }
    }
    return log;
}

}  // namespace penumbra
