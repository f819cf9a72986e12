// Cryptomatte, read back by a decoder written from the specification (1.2.0) in the tests'
// support (support/cryptomatte_decoder.h), sharing no code with the writer: MurmurHash3_x86_32
// against its published test vectors, the float conversion, the header's key, hash, conversion
// and manifest, and the coverage of two materials meeting at an oblique straight edge against
// the edge's exact area in each pixel.
// Also P and material_id, the multi-part layout, and oiiotool listing the channels.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "math/murmur_hash3.h"
#include "support/cryptomatte_decoder.h"
#include "support/render_text.h"

namespace penumbra {
namespace {

TEST(Cryptomatte, MurmurHash3MatchesThePublishedTestVectors) {
    // From the reference implementation's test suite and widely quoted verification values.
    const struct {
        const char* key;
        size_t length;
        uint32_t seed, hash;
    } vectors[] = {{"", 0, 0, 0x00000000u},
                   {"", 0, 1, 0x514e28b7u},
                   {"", 0, 0xffffffffu, 0x81f16f39u},
                   {"\0\0\0\0", 4, 0, 0x2362f9deu},
                   {"a", 1, 0x9747b28cu, 0x7fa09ea6u},
                   {"aa", 2, 0x9747b28cu, 0x5d211726u},
                   {"aaa", 3, 0x9747b28cu, 0x283e0130u},
                   {"aaaa", 4, 0x9747b28cu, 0x5a97808au},
                   {"abc", 3, 0x9747b28cu, 0xc84a62ddu},
                   {"abcd", 4, 0x9747b28cu, 0xf0478627u},
                   {"Hello, world!", 13, 0x9747b28cu, 0x24884cbau},
                   {"The quick brown fox jumps over the lazy dog", 43, 0x9747b28cu, 0x2fa826cdu}};
    for (const auto& v : vectors) {
        const std::string key(v.key, v.length);
        EXPECT_EQ(specMurmur3(key, v.seed), v.hash) << "decoder, \"" << key << "\"";
        EXPECT_EQ(murmurHash3_32(key, v.seed), v.hash) << "renderer, \"" << key << "\"";
    }
}

TEST(Cryptomatte, TheConversionNeverMakesADenormalInfOrNaN) {
    for (int i = 0; i < 20000; ++i) {
        const float id = specId("object_" + std::to_string(i));
        EXPECT_TRUE(std::isnormal(id)) << i;
    }
}

// --- a render ---------------------------------------------------------------------------------

// Top-down camera over the floor (y = 0): "left" covers the side x·cos + z·sin < d of an oblique
// line, "right" (just below) everything else; a pixel's footprint is an axis-aligned rectangle of
// the floor, so its exact coverage by "left" is the rectangle clipped by the half-plane.
constexpr int kSize = 24;
constexpr double kAngle = 0.35, kD = 0.1234;

std::string edgeScene(int spp, const std::string& parts) {
    const double c = std::cos(kAngle), s = std::sin(kAngle);
    // The line's point closest to the origin is d·(c, s); along it runs (−s, c).
    char left[512];
    std::snprintf(left, sizeof left,
                  R"({"type": "quad", "corner": [%.17g, 0, %.17g], "edge_u": [%.17g, 0, %.17g], "edge_v": [%.17g, 0, %.17g], "material": "left"})",
                  kD * c + 10 * s, kD * s - 10 * c, -20 * s, 20 * c, -10 * c, -10 * s);
    return std::string(R"({
      "film": {"width": 24, "height": 24},
      "camera": {"position": [0, 0.9, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "vfov": 60},
      "render": {"spp": )") + std::to_string(spp) + R"(},
      "materials": {"left": {"type": "matte", "color": 0.7}, "right": {"type": "matte", "color": 0.3}},
      "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}],
      "output": {"aovs": ["crypto_material", "P", "material_id"], "parts": ")" + parts + R"("},
      "objects": [)" + left + R"(,
        {"type": "quad", "corner": [-10, -0.001, -10], "edge_u": [0, 0, 20], "edge_v": [20, 0, 0], "material": "right"}]})";
}

// Area of the rectangle on the side x·c + z·s < d (Sutherland–Hodgman, then the shoelace formula).
double leftArea(double x0, double x1, double z0, double z1) {
    const double c = std::cos(kAngle), s = std::sin(kAngle);
    std::vector<std::pair<double, double>> in = {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}}, out;
    auto f = [&](const std::pair<double, double>& p) { return kD - (p.first * c + p.second * s); };
    for (size_t i = 0; i < in.size(); ++i) {
        const auto &a = in[i], &b = in[(i + 1) % in.size()];
        if (f(a) >= 0) out.push_back(a);
        if ((f(a) >= 0) != (f(b) >= 0)) {
            const double t = f(a) / (f(a) - f(b));
            out.push_back({a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)});
        }
    }
    double area = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        const auto &a = out[i], &b = out[(i + 1) % out.size()];
        area += a.first * b.second - b.first * a.second;
    }
    return std::abs(area) / 2;
}

class CryptomatteRender : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::path(::testing::TempDir()) / ("crypto_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::string render(int spp, const std::string& parts = "one") {
        const std::string scene = (dir_ / "edge.json").string(), exr = (dir_ / "edge.exr").string();
        std::ofstream(scene) << edgeScene(spp, parts);
        const std::string command = std::string(PENUMBRA_BINARY) + " " + scene + " -o " + exr + " -q";
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        return exr;
    }

    Decoded decode(const std::string& path, int subimage = 0) { return decodeCryptomatte(path, "CryptoMaterial", subimage); }

    std::filesystem::path dir_;
};

TEST_F(CryptomatteRender, HeaderManifestAndEdgeCoverageFollowTheSpecification) {
    const int grid = 16;  // spp = grid², stratified: one jittered sample per cell
    const Decoded d = decode(render(grid * grid));
    EXPECT_EQ(d.name, "CryptoMaterial");
    EXPECT_EQ(d.hash, "MurmurHash3_32");
    EXPECT_EQ(d.conversion, "uint32_to_float32");
    ASSERT_EQ(d.manifest.size(), 2u);
    for (const std::string name : {"left", "right"}) {
        uint32_t bits;
        const float id = specId(name);
        std::memcpy(&bits, &id, 4);
        EXPECT_EQ(d.manifest.at(name), hex8(bits)) << name;
    }
    for (int c = 0; c < d.spec.nchannels; ++c) {
        const std::string& name = d.spec.channelnames[size_t(c)];
        if (name.rfind("Crypto", 0) == 0 || name[0] == 'P' || name == "material_id.Y") {
            EXPECT_EQ(d.spec.channelformat(c), OIIO::TypeDesc::FLOAT) << name;
        }
    }

    // Each pixel's footprint on the floor, from the camera alone (support/render_text.h).
    const LoadedScene scene = loadSceneFromText(edgeScene(1, "one"), "edge.json", ".");
    const PerspectiveCamera camera(scene.camera, kSize, kSize);
    // A straight edge crosses at most 2·grid of the grid² strata, each of which may fall either way.
    const double bound = 2.0 * grid / (grid * grid);
    int edgePixels = 0;
    double worst = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Vec3d a = floorPoint(camera, x, y), b = floorPoint(camera, x + 1, y + 1);
            const double wx0 = std::min(a.x, b.x), wx1 = std::max(a.x, b.x);
            const double wz0 = std::min(a.z, b.z), wz1 = std::max(a.z, b.z);
            const double exact = leftArea(wx0, wx1, wz0, wz1) / ((wx1 - wx0) * (wz1 - wz0));
            const float left = d.matte(x, y, "left"), right = d.matte(x, y, "right");
            EXPECT_NEAR(left + right, 1.0f, 1e-6) << x << "," << y;
            EXPECT_NEAR(left, exact, bound) << x << "," << y;
            worst = std::max(worst, std::abs(left - exact));
            if (exact > 0.05 && exact < 0.95) ++edgePixels;
            // Ranked: the larger coverage first.
            EXPECT_GE(d.at(x, y, "CryptoMaterial00.G"), d.at(x, y, "CryptoMaterial00.A"));
            // material_id and P of the nearest hit: "left" (index 0) lies above "right".
            const float id = d.at(x, y, "material_id.Y");
            if (exact == 1) {
                EXPECT_EQ(id, 0.0f);
            } else if (exact == 0) {
                EXPECT_EQ(id, 1.0f);
            }
            const float py = d.at(x, y, "P.Y");
            EXPECT_TRUE(std::abs(py) < 1e-5f || std::abs(py + 0.001f) < 1e-5f) << py;
            // In the pixel's footprint on its plane: "right", 0.001 lower, sees 0.11 % wider.
            EXPECT_GE(d.at(x, y, "P.X"), wx0 - 0.0012 * std::abs(wx0) - 1e-6);
            EXPECT_LE(d.at(x, y, "P.X"), wx1 + 0.0012 * std::abs(wx1) + 1e-6);
        }
    EXPECT_GT(edgePixels, kSize / 2);
    std::printf("edge coverage: worst |coverage - exact| %.4f (bound %.4f) over %d edge pixels\n", worst, bound,
                edgePixels);
}

TEST_F(CryptomatteRender, MultiPartPutsEachAovInItsOwnPart) {
    const std::string exr = render(4, "per_aov");
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(exr);
    ASSERT_TRUE(in) << OIIO::geterror();
    std::vector<std::string> parts;
    for (int s = 0; in->seek_subimage(s, 0); ++s) parts.push_back(in->spec().get_string_attribute("name"));
    EXPECT_EQ(parts, (std::vector<std::string>{"rgba", "P", "material_id", "crypto_material"}));
    in->close();
    const Decoded crypto = decode(exr, 3);
    EXPECT_EQ(crypto.spec.nchannels, 12);
    EXPECT_EQ(crypto.manifest.size(), 2u);
    EXPECT_NEAR(crypto.matte(0, 0, "left") + crypto.matte(0, 0, "right"), 1.0f, 1e-6);
}

TEST_F(CryptomatteRender, OiiotoolReadsTheChannels) {
    if (std::system("command -v oiiotool >/dev/null 2>&1") != 0) GTEST_SKIP() << "oiiotool is not installed";
    const std::string exr = render(4);
    const std::string listing = (dir_ / "info.txt").string();
    ASSERT_EQ(std::system(("oiiotool --info -v " + exr + " > " + listing).c_str()), 0);
    std::ifstream in(listing);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* expected : {"CryptoMaterial00.R", "CryptoMaterial02.A", "P.X", "material_id.Y", "cryptomatte/"})
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
    // oiiotool's own channel arithmetic: the rank-0 id layer, extracted, equals ours.
    const std::string single = (dir_ / "rank0.exr").string();
    ASSERT_EQ(std::system(("oiiotool " + exr + " --ch CryptoMaterial00.R -o " + single).c_str()), 0);
    const Decoded all = decode(exr), rank0 = decode(single);
    ASSERT_EQ(rank0.spec.nchannels, 1);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            EXPECT_EQ(rank0.pixels[size_t(y * kSize + x)], all.at(x, y, "CryptoMaterial00.R")) << x << "," << y;
}

}  // namespace
}  // namespace penumbra
