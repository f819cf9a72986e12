// penumbra merge; what it checks, assembles and averages is in exr_merge.h.
#include "image/exr_merge.h"

#include <OpenEXR/ImfBoxAttribute.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "core/error.h"
#include "image/aov.h"
#include "image/cryptomatte.h"
#include "image/cryptomatte_merge.h"
#include "image/exr_layout.h"
#include "image/exr_reader.h"
#include "math/color.h"

namespace penumbra {

namespace {

using SampleRange = std::pair<int, int>;  // camera samples [first, second)

// What the merge needs to know of one file, from its header.
struct Part {
    std::string path;
    Imf::Header header;
    PixelBounds window;  // data window
    SampleRange samples;
    FilmTile tile;       // count 0: not a tile
};

std::string text(const PixelBounds& b) {
    return "[" + std::to_string(b.x0) + ", " + std::to_string(b.x1) + ") × [" + std::to_string(b.y0) + ", " +
           std::to_string(b.y1) + ")";
}
std::string text(const SampleRange& r) { return "[" + std::to_string(r.first) + ", " + std::to_string(r.second) + ")"; }
long long area(const PixelBounds& b) { return (long long)b.width() * b.height(); }
PixelBounds intersection(const PixelBounds& a, const PixelBounds& b) {
    return {std::max(a.x0, b.x0), std::min(a.x1, b.x1), std::max(a.y0, b.y0), std::min(a.y1, b.y1)};
}
bool inside(const PixelBounds& inner, const PixelBounds& outer) { return intersection(inner, outer) == inner; }

template <typename A>
const A* attribute(const Part& p, const char* name) {
    return p.header.findTypedAttribute<A>(name);
}
template <typename A>
const A& required(const Part& p, const char* name) {
    const A* a = attribute<A>(p, name);
    if (!a)
        throw Error(p.path + ": no " + name + " attribute: not an EXR penumbra wrote (penumbra merge takes those)");
    return *a;
}

std::string channelList(const Imf::Header& h) {
    std::string out;
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it)
        out += (out.empty() ? "" : ",") + std::string(it.name()) + (it.channel().type == Imf::HALF ? "(half)" : "");
    return out;
}

Part readPart(const std::string& path) {
    Part p{path, readExrHeader(path), {}, {}, {}};
    p.window = boundsOf(p.header.dataWindow());
    const Imath::V2i range = required<Imf::V2iAttribute>(p, kSampleRangeAttribute).value();
    const int spp = required<Imf::IntAttribute>(p, "penumbra:spp").value();
    if (!(0 <= range.x && range.x < range.y && range.y <= spp))
        throw Error(path + ": penumbra:sampleRange " + text(SampleRange{range.x, range.y}) + " is not a part of its " +
                    std::to_string(spp) + " samples");
    p.samples = {range.x, range.y};
    if (const auto* tile = attribute<Imf::V2iAttribute>(p, kTileAttribute)) {
        p.tile.index = tile->value().x;
        p.tile.count = tile->value().y;
        p.tile.window = boundsOf(required<Imf::Box2iAttribute>(p, kTiledWindowAttribute).value());
    }
    return p;
}

// `p` belongs with `first`: the same image, seed, samples, scene, renderer and channels.
void checkBelongs(const Part& p, const Part& first) {
    const std::string notTogether = ": not parts of one image";
    const PixelBounds display = boundsOf(p.header.displayWindow()), firstDisplay = boundsOf(first.header.displayWindow());
    if (!(display == firstDisplay))
        throw Error(p.path + ": image " + text(display) + " differs from " + first.path + "'s " + text(firstDisplay) +
                    notTogether);
    auto same = [&](const char* name, const std::string& a, const std::string& b, const std::string& what) {
        if (a != b)
            throw Error(p.path + ": " + what + " " + a + " differs from " + first.path + "'s " + b + " (" + name + ")" +
                        notTogether);
    };
    auto str = [](const Part& q, const char* name) { return required<Imf::StringAttribute>(q, name).value(); };
    same("penumbra:seed", str(p, "penumbra:seed"), str(first, "penumbra:seed"), "seed");
    same("penumbra:spp", std::to_string(required<Imf::IntAttribute>(p, "penumbra:spp").value()),
         std::to_string(required<Imf::IntAttribute>(first, "penumbra:spp").value()), "spp");
    same(kSceneHashAttribute, str(p, kSceneHashAttribute), str(first, kSceneHashAttribute),
         "scene hash (another scene file, or other overrides)");
    same("Software", str(p, "Software"), str(first, "Software"), "renderer");
    same("channels", channelList(p.header), channelList(first.header), "channels");
}

// The merged data window: the window the tiles split, or the bounding box of every file.
PixelBounds mergedWindow(const std::vector<Part>& parts) {
    const Part* tiled = nullptr;
    for (const Part& p : parts) {
        if (p.tile.count == 0) continue;
        if (tiled && !(p.tile.window == tiled->tile.window))
            throw Error(p.path + ": tiles window " + text(p.tile.window) + ", " + tiled->path + " tiles window " +
                        text(tiled->tile.window) + ": not tiles of one image");
        tiled = &p;
    }
    if (tiled) return tiled->tile.window;
    PixelBounds box = parts[0].window;
    for (const Part& p : parts)
        box = {std::min(box.x0, p.window.x0), std::max(box.x1, p.window.x1), std::min(box.y0, p.window.y0),
               std::max(box.y1, p.window.y1)};
    return box;
}

// The sample ranges must cover [0, spp) once; returns them in order.
std::vector<SampleRange> checkSampleRanges(const std::map<SampleRange, std::vector<const Part*>>& byRange, int spp) {
    std::vector<SampleRange> ranges;
    int next = 0;
    const Part* previous = nullptr;
    for (const auto& [range, files] : byRange) {
        if (range.first < next)
            throw Error(files[0]->path + ": samples " + text(range) + " overlap " + previous->path + "'s " +
                        text(previous->samples));
        if (range.first > next)
            throw Error("samples " + text(SampleRange{next, range.first}) + " of " + std::to_string(spp) +
                        " are in no file: an spp part is missing");
        ranges.push_back(range);
        next = range.second;
        previous = files[0];
    }
    if (next < spp)
        throw Error("samples " + text(SampleRange{next, spp}) + " of " + std::to_string(spp) + " are in no file: an spp part is missing");
    return ranges;
}

// One sample range's files must cover `window` once; what is missing goes into `missing`.
void checkCoverage(const std::vector<const Part*>& files, const SampleRange& range, const PixelBounds& window,
                   std::vector<std::string>& missing) {
    long long covered = 0;
    for (size_t i = 0; i < files.size(); ++i) {
        const Part& a = *files[i];
        if (!inside(a.window, window))
            throw Error(a.path + ": pixels " + text(a.window) + " reach outside the merged window " + text(window));
        for (size_t j = 0; j < i; ++j) {
            const PixelBounds both = intersection(a.window, files[j]->window);
            if (both.width() > 0 && both.height() > 0)
                throw Error(a.path + " and " + files[j]->path + " both hold pixels " + text(both) + " of samples " +
                            text(range));
        }
        covered += area(a.window);
    }
    if (covered == area(window)) return;
    const std::string of = " of samples " + text(range);
    const auto tiled = std::find_if(files.begin(), files.end(), [](const Part* p) { return p->tile.count > 0; });
    if (tiled != files.end()) {
        const FilmTile& tile = (*tiled)->tile;
        std::vector<bool> present(size_t(tile.count), false);
        for (const Part* p : files)
            if (p->tile.count == tile.count && p->tile.index >= 0 && p->tile.index < tile.count)
                present[size_t(p->tile.index)] = true;
        std::string list;
        for (int i = 0; i < tile.count; ++i)
            if (!present[size_t(i)]) {
                const PixelBounds rows = tileOf(tile.window, i, tile.count);
                list += (list.empty() ? "" : ", ") + std::to_string(i) + " (rows " + std::to_string(rows.y0) + "–" +
                        std::to_string(rows.y1 - 1) + ")";
            }
        if (!list.empty()) {
            missing.push_back("tiles " + list + " of " + std::to_string(tile.count) + of);
            return;
        }
    }
    missing.push_back(std::to_string(area(window) - covered) + " of the " + std::to_string(area(window)) +
                      " pixels of " + text(window) + of + " are in no file");
}

// Each output channel: its merge rule and its accumulated values over the merged window.
struct MergedChannel {
    std::string name;
    Imf::PixelType type;
    PartsMerge rule;
    std::vector<float> values;
};

PartsMerge ruleOf(const std::string& channel) {
    const AovInfo* aov = aovOfChannel(channel);
    return aov ? aov->partsMerge : PartsMerge::Mean;  // R, G, B, A
}

// A Cryptomatte layer among the merged channels: where its ranks' ids and coverages are (indices
// into them), and the ids' coverages summed over the parts.
struct CryptoLayerMerge {
    size_t id[kCryptomatteRanks], coverage[kCryptomatteRanks];
    RankedCoverageMerge ranks;
};

// Every Cryptomatte layer of the channels (those of rule RankedCoverage), found by its first
// rank's id channel ("CryptoObject00.R").
std::vector<CryptoLayerMerge> cryptoLayers(const std::vector<MergedChannel>& merged, size_t pixels,
                                           const std::string& file) {
    std::vector<CryptoLayerMerge> layers;
    auto indexOf = [&](const std::string& name) {
        for (size_t c = 0; c < merged.size(); ++c)
            if (merged[c].name == name) return c;
        throw Error(file + ": channel " + name + " is missing: an incomplete Cryptomatte layer cannot be merged");
    };
    const std::string first = cryptomatteChannel("", 0, false);
    for (const MergedChannel& c : merged) {
        if (c.rule != PartsMerge::RankedCoverage || c.name.size() <= first.size() ||
            c.name.compare(c.name.size() - first.size(), first.size(), first) != 0)
            continue;
        const std::string layer = c.name.substr(0, c.name.size() - first.size());
        CryptoLayerMerge l{{}, {}, RankedCoverageMerge(pixels)};
        for (int r = 0; r < kCryptomatteRanks; ++r) {
            l.id[r] = indexOf(cryptomatteChannel(layer, r, false));
            l.coverage[r] = indexOf(cryptomatteChannel(layer, r, true));
        }
        layers.push_back(std::move(l));
    }
    return layers;
}

// Pooled mean luminance and M2 (sum of squared deviations) per pixel, Chan et al.'s pairwise
// update, for the standard error over several parts.
struct PooledMoments {
    std::vector<double> count, mean, m2;
    explicit PooledMoments(size_t pixels) : count(pixels, 0), mean(pixels, 0), m2(pixels, 0) {}
    void add(size_t i, double n, double partMean, double partM2) {
        const double total = count[i] + n, delta = partMean - mean[i];
        mean[i] += delta * n / total;
        m2[i] += partM2 + delta * delta * count[i] * n / total;
        count[i] = total;
    }
};

const ExrChannelPixels* find(const std::vector<ExrChannelPixels>& channels, const char* name) {
    for (const ExrChannelPixels& c : channels)
        if (c.name == name) return &c;
    return nullptr;
}

// Adds one file's pixels (m of the spp's n samples) into the merged channels, row by row.
void accumulate(const Part& part, const std::vector<ExrChannelPixels>& pixels, int spp, bool copy,
                const PixelBounds& window, std::vector<MergedChannel>& merged, std::optional<PooledMoments>& moments,
                std::vector<CryptoLayerMerge>& crypto) {
    const int m = part.samples.second - part.samples.first;
    const float weight = float(m) / float(spp);
    const size_t width = size_t(part.window.width());
    // Where row y of this file starts in the file's and in the merged buffers.
    auto inRow = [&](int y) { return size_t(y - part.window.y0) * width; };
    auto outRow = [&](int y) {
        return size_t(y - window.y0) * size_t(window.width()) + size_t(part.window.x0 - window.x0);
    };
    const ExrChannelPixels* alpha = find(pixels, "A");
    for (size_t c = 0; c < merged.size(); ++c) {
        MergedChannel& out = merged[c];
        for (int y = part.window.y0; y < part.window.y1; ++y) {
            const float* in = pixels[c].values.data() + inRow(y);
            float* o = out.values.data() + outRow(y);
            if (copy) {
                std::copy(in, in + width, o);
                continue;
            }
            const float* a = alpha ? alpha->values.data() + inRow(y) : nullptr;
            for (size_t x = 0; x < width; ++x) switch (out.rule) {
                    case PartsMerge::Mean: o[x] += weight * in[x]; break;
                    case PartsMerge::Minimum: o[x] = std::min(o[x], in[x]); break;
                    case PartsMerge::Sum: o[x] += in[x]; break;
                    // The part's mean over its hits (A × m of them) times its hits: its sum, whose
                    // total is normalised at the end.
                    case PartsMerge::Direction: o[x] += std::round((a ? a[x] : 1.0f) * float(m)) * in[x]; break;
                    case PartsMerge::StandardError: break;  // pooled below
                    case PartsMerge::RankedCoverage: break; // summed per id below
                    case PartsMerge::Refused: break;        // refused before any pixel is read
                }
        }
    }
    if (copy) return;
    for (CryptoLayerMerge& l : crypto)
        for (int y = part.window.y0; y < part.window.y1; ++y)
            for (size_t x = 0; x < width; ++x)
                for (int r = 0; r < kCryptomatteRanks; ++r) {
                    const float coverage = pixels[l.coverage[r]].values[inRow(y) + x];
                    if (coverage > 0) l.ranks.add(outRow(y) + x, pixels[l.id[r]].values[inRow(y) + x], weight * coverage);
                }
    const ExrChannelPixels* error = find(pixels, "error.Y");
    if (!error || !moments) return;
    const ExrChannelPixels *r = find(pixels, "R"), *g = find(pixels, "G"), *b = find(pixels, "B");
    if (!r || !g || !b) return;
    for (int y = part.window.y0; y < part.window.y1; ++y)
        for (size_t x = 0; x < width; ++x) {
            const size_t i = inRow(y) + x;
            const double mean = Color(r->values[i], g->values[i], b->values[i]).luminance();
            // error² = M2 / (m (m − 1)), the renderer's i.i.d. formula
            const double e = error->values[i], m2 = m > 1 ? e * e * double(m) * double(m - 1) : 0.0;
            moments->add(outRow(y) + x, m, mean, m2);
        }
}

void finish(std::vector<MergedChannel>& merged, const std::optional<PooledMoments>& moments,
            const std::vector<CryptoLayerMerge>& crypto) {
    for (const CryptoLayerMerge& l : crypto)
        for (size_t i = 0; i < merged[0].values.size(); ++i) {
            float pairs[2 * kCryptomatteRanks];
            l.ranks.ranks(i, pairs);
            for (int r = 0; r < kCryptomatteRanks; ++r) {
                merged[l.id[r]].values[i] = pairs[2 * r];
                merged[l.coverage[r]].values[i] = pairs[2 * r + 1];
            }
        }
    for (MergedChannel& c : merged) {
        if (c.rule == PartsMerge::StandardError && moments)
            for (size_t i = 0; i < c.values.size(); ++i) {
                const double n = moments->count[i];
                c.values[i] = n > 1 ? float(std::sqrt(moments->m2[i] / (n * (n - 1)))) : 0.0f;
            }
    }
    // The direction channels, as one vector per pixel (N.X, N.Y, N.Z are adjacent in EXR order).
    for (size_t c = 0; c + 2 < merged.size(); ++c) {
        if (merged[c].rule != PartsMerge::Direction) continue;
        std::vector<float>&x = merged[c].values, &y = merged[c + 1].values, &z = merged[c + 2].values;
        for (size_t i = 0; i < x.size(); ++i) {
            const float length = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
            if (length > 0) {
                x[i] /= length;
                y[i] /= length;
                z[i] /= length;
            }
        }
        c += 2;
    }
}

Imf::Header mergedHeader(const std::vector<Part>& parts, const PixelBounds& window, int spp) {
    // The first part's attributes but the tile's and the file-structure ones. Copied one by one
    // rather than erased: OpenEXR 3.1's Header::erase drops an attribute without freeing it.
    Imf::Header header;
    for (auto it = parts[0].header.begin(); it != parts[0].header.end(); ++it) {
        const std::string name = it.name();
        bool dropped = name == kTileAttribute || name == kTiledWindowAttribute;
        for (const char* structural : {"tiles", "chunkCount", "type", "name", "version"}) dropped = dropped || name == structural;
        if (!dropped) header.insert(name, it.attribute());
    }
    header.dataWindow() = boxOf(window);
    header.insert(kSampleRangeAttribute, Imf::V2iAttribute(Imath::V2i(0, spp)));
    double seconds = 0;
    for (const Part& p : parts)
        if (const auto* t = attribute<Imf::FloatAttribute>(p, "penumbra:renderTime")) seconds += t->value();
    header.insert("penumbra:renderTime", Imf::FloatAttribute(float(seconds)));
    header.insert(kMergedFromAttribute, Imf::IntAttribute(int(parts.size())));
    return header;
}

}  // namespace

MergeReport mergeExrFiles(const std::vector<std::string>& inputs, const std::string& output, int threads) {
    if (inputs.empty()) throw Error("penumbra merge: no input files");
    // OpenEXR's pool (de)compresses blocks of lines in parallel: most of a merge's time.
    Imf::setGlobalThreadCount(std::max(0, threads));
    std::vector<Part> parts;
    parts.reserve(inputs.size());
    for (const std::string& path : inputs) {
        parts.push_back(readPart(path));
        checkBelongs(parts.back(), parts.front());
    }
    const int spp = required<Imf::IntAttribute>(parts[0], "penumbra:spp").value();

    std::map<SampleRange, std::vector<const Part*>> byRange;
    for (const Part& p : parts) byRange[p.samples].push_back(&p);
    const std::vector<SampleRange> ranges = checkSampleRanges(byRange, spp);
    const PixelBounds window = mergedWindow(parts);
    std::vector<std::string> missing;
    for (const SampleRange& r : ranges) checkCoverage(byRange[r], r, window, missing);
    if (!missing.empty()) {
        std::string list;
        for (const std::string& m : missing) list += "\n  missing: " + m;
        throw Error(output + ": not written, the files given do not make the whole image:" + list);
    }

    // One part: a copy, bit for bit. Several: each channel by its rule.
    const bool copy = ranges.size() == 1;
    const size_t pixelCount = size_t(area(window));
    std::vector<MergedChannel> merged;
    for (auto it = parts[0].header.channels().begin(); it != parts[0].header.channels().end(); ++it) {
        const PartsMerge rule = ruleOf(it.name());
        if (rule == PartsMerge::Refused && !copy)
            throw Error(output + ": not written, channel " + it.name() + " (AOV " + aovOfChannel(it.name())->name +
                        ") cannot be merged from spp parts (a nearest hit or a ratio is no mean of the parts'); "
                        "render it without render.spp_split (tiles merge), or leave it out of output.aovs");
        const float start = rule == PartsMerge::Minimum && !copy ? std::numeric_limits<float>::infinity() : 0.0f;
        merged.push_back({it.name(), it.channel().type, rule, std::vector<float>(pixelCount, start)});
    }
    std::optional<PooledMoments> moments;
    if (!copy && parts[0].header.channels().findChannel("error.Y")) moments.emplace(pixelCount);
    std::vector<CryptoLayerMerge> crypto =
        copy ? std::vector<CryptoLayerMerge>() : cryptoLayers(merged, pixelCount, parts[0].path);
    for (const Part& p : parts) accumulate(p, readExrPixels(p.path), spp, copy, window, merged, moments, crypto);
    if (!copy) finish(merged, moments, crypto);

    std::vector<ExrChannelSource> sources;
    for (const MergedChannel& c : merged) sources.push_back({c.name, c.type, c.values.data(), 1});
    writeExrFile(output, mergedHeader(parts, window, spp), sources);

    MergeReport report;
    report.files = parts.size();
    report.sppParts = ranges.size();
    report.channels = merged.size();
    const PixelBounds display = boundsOf(parts[0].header.displayWindow());
    report.fullWidth = display.width();
    report.fullHeight = display.height();
    report.window = window;
    return report;
}

}  // namespace penumbra
