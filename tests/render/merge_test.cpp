// penumbra --tile, --spp-split and penumbra merge, through the binary, with the EXRs read back by
// OpenImageIO (not by the merge's own reader): merged tiles are the single-process render bit for
// bit; merged spp parts are its average within the stated float bound; parts of different images,
// missing parts, overlaps and foreign files are refused with the file and the reason, and then
// nothing is written.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli_fixture.h"
#include "support/cryptomatte_decoder.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

// Every channel as floats (half converts exactly), with the spec for windows, types, attributes.
struct Image {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;  // spec.nchannels per pixel, data window, row-major
    float at(int x, int y, int c) const {
        return pixels[(size_t(y - spec.y) * size_t(spec.width) + size_t(x - spec.x)) * size_t(spec.nchannels) + size_t(c)];
    }
    int channel(const std::string& name) const { return spec.channelindex(name); }
};

Image readImage(const std::string& path) {
    Image image;
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in) return image;
    image.spec = in->spec();
    image.pixels.resize(image.spec.image_pixels() * size_t(image.spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()));
    return image;
}

std::string channelTypes(const OIIO::ImageSpec& spec) {
    std::string out;
    for (int c = 0; c < spec.nchannels; ++c) out += spec.channelnames[size_t(c)] + ":" + spec.channelformat(c).c_str() + " ";
    return out;
}

// Same windows, channels and channel types, and every pixel's bits.
void expectBitIdentical(const Image& a, const Image& b) {
    EXPECT_EQ(a.spec.full_width, b.spec.full_width);
    EXPECT_EQ(a.spec.full_height, b.spec.full_height);
    EXPECT_EQ(a.spec.x, b.spec.x);
    EXPECT_EQ(a.spec.y, b.spec.y);
    EXPECT_EQ(a.spec.width, b.spec.width);
    EXPECT_EQ(a.spec.height, b.spec.height);
    EXPECT_EQ(channelTypes(a.spec), channelTypes(b.spec));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
}

class Merge : public CliFixture {
  protected:
    // The default scene, small, every AOV: `penumbra <scene> <args> -o <name>`.
    void render(const std::string& name, const std::string& args, const std::string& resolution = "64x48") const {
        const CliResult r = invoke(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/default.json -q -t 2 --resolution " +
                                   resolution + " --aovs depth,normal,albedo,samples,spp,error " + args + " -o " + path(name));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    CliResult merge(const std::vector<std::string>& names, const std::string& out) const {
        std::string args = "merge";
        for (const std::string& n : names) args += " " + path(n);
        return invoke(args + " -o " + path(out));
    }
    std::string read(const std::string& name) const {
        std::ifstream in(path(name));
        return std::string(std::istreambuf_iterator<char>(in), {});
    }
};

TEST_F(Merge, TilesAreBitIdenticalToTheWholeRender) {
    render("whole.exr", "--spp 4");
    std::vector<std::string> tiles;
    for (int i = 0; i < 5; ++i) {  // 48 rows in 5 bands of 9 or 10
        tiles.push_back("tile" + std::to_string(i) + ".exr");
        render(tiles.back(), "--spp 4 --tile " + std::to_string(i) + "/5");
    }
    const Image tile = readImage(path("tile1.exr"));
    EXPECT_EQ(tile.spec.y, 9);
    EXPECT_EQ(tile.spec.height, 10);
    EXPECT_EQ(tile.spec.width, 64);
    const CliResult r = merge({tiles[3], tiles[0], tiles[4], tiles[2], tiles[1]}, "merged.exr");  // any order
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("5 files (1 spp part)"), std::string::npos) << r.err;
    const Image whole = readImage(path("whole.exr")), merged = readImage(path("merged.exr"));
    expectBitIdentical(whole, merged);

    // The header is the render's, saying what it was made of and no longer that it is a tile.
    EXPECT_EQ(merged.spec.get_int_attribute("penumbra:mergedFrom"), 5);
    EXPECT_EQ(merged.spec.get_int_attribute("penumbra:spp"), 4);
    EXPECT_EQ(merged.spec.get_string_attribute("penumbra:sceneHash"), whole.spec.get_string_attribute("penumbra:sceneHash"));
    EXPECT_EQ(merged.spec.find_attribute("penumbra:tile"), nullptr);
    EXPECT_NE(tile.spec.find_attribute("penumbra:tile"), nullptr);
    const OIIO::ParamValue* range = merged.spec.find_attribute("penumbra:sampleRange");
    ASSERT_NE(range, nullptr);
    ASSERT_EQ(range->type().basetype, OIIO::TypeDesc::INT);
    ASSERT_EQ(range->type().numelements() * range->type().aggregate, 2u);
    EXPECT_EQ(static_cast<const int*>(range->data())[0], 0);
    EXPECT_EQ(static_cast<const int*>(range->data())[1], 4);
    for (const char* matrix : {"worldToCamera", "worldToNDC"}) {
        const OIIO::ParamValue *a = whole.spec.find_attribute(matrix), *b = merged.spec.find_attribute(matrix);
        ASSERT_TRUE(a && b) << matrix;
        EXPECT_EQ(std::memcmp(a->data(), b->data(), 16 * sizeof(float)), 0) << matrix;
    }
}

TEST_F(Merge, TilesOfACropMakeTheCrop) {
    render("crop.exr", "--spp 2 --pixelbounds 5,50,7,40");
    for (int i = 0; i < 3; ++i)
        render("t" + std::to_string(i) + ".exr", "--spp 2 --pixelbounds 5,50,7,40 --tile " + std::to_string(i) + "/3");
    ASSERT_EQ(merge({"t0.exr", "t1.exr", "t2.exr"}, "merged.exr").status, 0);
    expectBitIdentical(readImage(path("crop.exr")), readImage(path("merged.exr")));
}

TEST_F(Merge, SppPartsAverageToTheWholeRender) {
    // n = 16 samples (4×4 strata) in K = 3 parts of 5, 5 and 6, each part in 2 tiles; float beauty.
    const int n = 16, parts = 3;
    render("whole.exr", "--spp 16 --set output.format=float");
    std::vector<std::string> files;
    for (int k = 0; k < parts; ++k)
        for (int i = 0; i < 2; ++i) {
            files.push_back("p" + std::to_string(k) + "t" + std::to_string(i) + ".exr");
            render(files.back(), "--spp 16 --set output.format=float --spp-split " + std::to_string(k) + "/3 --tile " +
                                     std::to_string(i) + "/2");
        }
    const CliResult r = merge(files, "merged.exr");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("6 files (3 spp parts)"), std::string::npos) << r.err;
    const Image whole = readImage(path("whole.exr")), merged = readImage(path("merged.exr"));
    ASSERT_EQ(channelTypes(whole.spec), channelTypes(merged.spec));
    ASSERT_EQ(whole.pixels.size(), merged.pixels.size());

    // Sums of non-negative floats in another order and grouping: the whole render is within
    // (n + 1)·u of the exact mean, the merge within (n + K + 2)·u (u = 2⁻²⁴).
    const double floatBound = (2 * n + parts + 3) * std::ldexp(1.0, -24);
    // Half channels are rounded in each part and again after averaging: a few units of 2⁻¹¹.
    const double halfBound = std::ldexp(1.0, -9);
    int checked = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < whole.spec.nchannels; ++c) {
                const std::string name = whole.spec.channelnames[size_t(c)];
                const double a = whole.at(x, y, c), b = merged.at(x, y, c);
                if (name == "Z" || name == "spp.Y") {
                    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << name << " at " << x << "," << y;  // min and sum: exact
                } else if (name == "error.Y") {
                    // Pooled from each part's mean luminance and standard error (Chan et al.).
                    EXPECT_NEAR(b, a, 1e-3 * a + 1e-6) << name << " at " << x << "," << y;
                } else if (whole.spec.channelformat(c) == OIIO::TypeDesc::HALF) {
                    const double scale = name[0] == 'N' ? 1.0 : std::abs(a);  // normals: unit vectors
                    EXPECT_LE(std::abs(a - b), halfBound * scale + 1e-7) << name << " at " << x << "," << y;
                } else {
                    EXPECT_LE(std::abs(a - b), floatBound * std::max(std::abs(a), std::abs(b))) << name << " at " << x << "," << y;
                }
                ++checked;
            }
    EXPECT_EQ(checked, 64 * 48 * 14);
    EXPECT_EQ(merged.spec.get_int_attribute("penumbra:mergedFrom"), 6);
}

TEST_F(Merge, PartsOfDifferentImagesAreRefused) {
    render("a.exr", "--spp 2 --tile 0/2");
    render("seed.exr", "--spp 2 --tile 1/2 --seed 3");
    render("spp.exr", "--spp 4 --tile 1/2");
    render("scene.exr", "--spp 2 --tile 1/2 --set camera.vfov=30");
    render("size.exr", "--spp 2 --tile 1/2", "64x50");
    write("out.exr", "precious");
    struct Case {
        const char* file;
        const char* words;
    };
    for (const Case& c : {Case{"seed.exr", "seed 3 differs from"}, Case{"spp.exr", "spp 4 differs from"},
                          Case{"scene.exr", "scene hash (another scene file, or other overrides)"},
                          Case{"size.exr", "image [0, 64) × [0, 50) differs from"}}) {
        const CliResult r = merge({"a.exr", c.file}, "out.exr");
        EXPECT_EQ(r.status, 1) << c.file;
        EXPECT_NE(r.err.find(path(c.file) + ": " + c.words), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("not parts of one image"), std::string::npos) << r.err;
    }
    EXPECT_EQ(read("out.exr"), "precious");
}

TEST_F(Merge, MissingTilesAndPartsAreReportedAndNothingIsWritten) {
    for (int i : {0, 2}) render("t" + std::to_string(i) + ".exr", "--spp 4 --tile " + std::to_string(i) + "/4");
    CliResult r = merge({"t0.exr", "t2.exr"}, "out.exr");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("missing: tiles 1 (rows 12–23), 3 (rows 36–47) of 4 of samples [0, 4)"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.exr")));

    render("s0.exr", "--spp 4 --spp-split 0/2");
    r = merge({"s0.exr"}, "out.exr");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("samples [2, 4) of 4 are in no file: an spp part is missing"), std::string::npos) << r.err;

    // Crops without tile numbers: the pixels missing from their bounding box are counted.
    render("c0.exr", "--spp 4 --pixelbounds 0,10,0,5");
    render("c1.exr", "--spp 4 --pixelbounds 10,20,5,10");
    r = merge({"c0.exr", "c1.exr"}, "out.exr");
    EXPECT_NE(r.err.find("missing: 100 of the 200 pixels of [0, 20) × [0, 10) of samples [0, 4) are in no file"),
              std::string::npos) << r.err;
    for (const auto& entry : fs::directory_iterator(dir_))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(Merge, OverlapsAndForeignFilesAreRefused) {
    render("t0.exr", "--spp 2 --tile 0/2");
    render("t1.exr", "--spp 2 --tile 1/2");
    CliResult r = merge({"t0.exr", "t1.exr", "t0.exr"}, "out.exr");
    EXPECT_NE(r.err.find("t0.exr both hold pixels [0, 64) × [0, 24) of samples [0, 2)"), std::string::npos) << r.err;

    // An EXR another program wrote, without the penumbra: attributes.
    {
        const OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::HALF);
        auto out = OIIO::ImageOutput::create(path("other.exr"));
        ASSERT_TRUE(out && out->open(path("other.exr"), spec));
        std::vector<float> zeros(48, 0.0f);
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, zeros.data()));
        out->close();
    }
    r = merge({"other.exr"}, "out.exr");
    EXPECT_NE(r.err.find("other.exr: no penumbra:sampleRange attribute: not an EXR penumbra wrote"), std::string::npos)
        << r.err;
    write("text.exr", "not an image");
    r = merge({"t0.exr", "text.exr"}, "out.exr");
    EXPECT_NE(r.err.find("text.exr: not a readable EXR file"), std::string::npos) << r.err;
    r = merge({"t0.exr", "absent.exr"}, "out.exr");
    EXPECT_NE(r.err.find("absent.exr: cannot open: No such file or directory"), std::string::npos) << r.err;
    EXPECT_NE(invoke("merge " + path("t0.exr")).status, 0) << "-o is required";
    EXPECT_FALSE(fs::exists(path("out.exr")));
}

TEST_F(Merge, TileAndSplitFlagsAreChecked) {
    EXPECT_NE(invoke(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/default.json --tile 3").err.find("expected i/N"),
              std::string::npos);
    const CliResult r = invoke(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/default.json --resolution 8x6 --tile 3/7");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("/film/tile: expected [i, n] with 0 <= i < n <= 6"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

// The compositing AOVs: tiles of every one merge bit for bit (copies); spp parts of the radiance
// layers average to the whole render (half channels: within a few units of 2⁻¹¹), those of the
// Cryptomattes re-rank to the whole render's coverage; the AOVs whose rule is "refused"
// (nearest-hit P and ids, the shadow matte's ratio) stop an spp merge with the channel named, and
// nothing is written.
class MergeLayers : public Merge {
  protected:
    void renderLayers(const std::string& name, const std::string& aovs, const std::string& args) const {
        const CliResult r = invoke(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/seed.json -q -t 2 --resolution 48x36 --aovs " +
                                   aovs + " " + args + " -o " + path(name));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    // whole.exr at `spp`, the same as two parts of `split` ("--tile" or "--spp-split"), and the
    // parts merged into merged.exr; returns the merge's result.
    CliResult renderWholeAndMergedHalves(const std::string& aovs, int spp, const std::string& split) const {
        const std::string samples = "--spp " + std::to_string(spp);
        renderLayers("whole.exr", aovs, samples);
        renderLayers("part0.exr", aovs, samples + " " + split + " 0/2");
        renderLayers("part1.exr", aovs, samples + " " + split + " 1/2");
        return merge({"part0.exr", "part1.exr"}, "merged.exr");
    }
};

TEST_F(MergeLayers, TilesOfEveryLayerMergeBitForBit) {
    const std::string all = "diffuse_direct,specular_direct,reflection,transmission,emission,light_groups,shadow,P,"
                            "material_id,crypto_material,object_id,crypto_object";
    const CliResult r = renderWholeAndMergedHalves(all, 4, "--tile");
    ASSERT_EQ(r.status, 0) << r.err;
    expectBitIdentical(readImage(path("whole.exr")), readImage(path("merged.exr")));
}

TEST_F(MergeLayers, SppPartsOfRadianceLayersAverageAndNearestHitsAreRefused) {
    const std::string radiance = "diffuse_direct,specular_direct,reflection,transmission,emission,light_groups";
    ASSERT_EQ(renderWholeAndMergedHalves(radiance, 16, "--spp-split").status, 0);
    const Image whole = readImage(path("whole.exr")), merged = readImage(path("merged.exr"));
    ASSERT_EQ(channelTypes(whole.spec), channelTypes(merged.spec));
    for (size_t i = 0; i < whole.pixels.size(); ++i)
        EXPECT_LE(std::abs(whole.pixels[i] - merged.pixels[i]), std::ldexp(1.0, -9) * std::abs(whole.pixels[i]) + 1e-7)
            << whole.spec.channelnames[i % size_t(whole.spec.nchannels)];

    for (const char* refused : {"P", "material_id", "object_id", "shadow"}) {
        renderLayers("c0.exr", refused, "--spp 4 --spp-split 0/2");
        renderLayers("c1.exr", refused, "--spp 4 --spp-split 1/2");
        write("out.exr", "precious");
        const CliResult r = merge({"c0.exr", "c1.exr"}, "out.exr");
        EXPECT_EQ(r.status, 1) << refused;
        EXPECT_NE(r.err.find(std::string("(AOV ") + refused + ") cannot be merged from spp parts"), std::string::npos)
            << r.err;
        EXPECT_EQ(read("out.exr"), "precious");
    }
}

// Parts of an spp split take the whole render's own samples (keyed by pixel and sample index), so
// an id's merged coverage, Σ over the parts of (its samples in the part / m)·(m / n), is the whole
// render's (its samples / n) up to float rounding — a bound far inside any statistical one — for
// every pixel whose ids all fit the ranks (fewer than six in the whole render: then no part
// dropped one), and the ids are exactly the same set.
TEST_F(MergeLayers, SppPartsOfCryptomattesReRankToTheWholeRendersCoverage) {
    const std::string crypto = "crypto_material,crypto_object";
    ASSERT_EQ(renderWholeAndMergedHalves(crypto, 16, "--spp-split").status, 0);
    for (const char* layer : {"CryptoMaterial", "CryptoObject"}) {
        const Decoded whole = decodeCryptomatte(path("whole.exr"), layer), merged = decodeCryptomatte(path("merged.exr"), layer);
        EXPECT_EQ(merged.manifest, whole.manifest);
        int compared = 0, mixed = 0;
        for (int y = 0; y < whole.spec.height; ++y)
            for (int x = 0; x < whole.spec.width; ++x) {
                const std::vector<std::pair<float, float>> w = whole.ranks(x, y), m = merged.ranks(x, y);
                for (size_t r = 1; r < m.size(); ++r) EXPECT_GE(m[r - 1].second, m[r].second) << layer;
                if (w.size() >= 6) continue;
                ++compared;
                mixed += w.size() > 1;
                ASSERT_EQ(m.size(), w.size()) << layer << " at " << x << "," << y;
                for (const auto& [id, coverage] : w) {
                    const auto same = std::find_if(m.begin(), m.end(), [&](const auto& p) { return p.first == id; });
                    ASSERT_NE(same, m.end()) << layer << " at " << x << "," << y;
                    EXPECT_NEAR(same->second, coverage, 4e-7) << layer << " at " << x << "," << y;
                }
            }
        EXPECT_GT(compared, whole.spec.width * whole.spec.height * 9 / 10) << layer;
        EXPECT_GT(mixed, 0) << layer;
    }
}

}  // namespace
}  // namespace penumbra
