// PNG and JPEG encoders: what libpng / libjpeg report comes back as an exception (through
// their longjmp error paths), and PNG is lossless.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/jpeg_encoder.h"
#include "image/png_encoder.h"
#include "support/temp_folder.h"

namespace penumbra {
namespace {

// A 5 × 3 image with every byte different, so a swapped channel or row shows.
std::vector<uint8_t> testPixels() {
    std::vector<uint8_t> rgb(5 * 3 * 3);
    for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(i * 37 + 11);
    return rgb;
}

std::string messageOf(void (*encode)()) {
    try {
        encode();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected std::runtime_error";
    return {};
}

TEST(Encoders, PngIsLossless) {
    const std::vector<uint8_t> rgb = testPixels();
    const std::vector<uint8_t> png = encodePng(5, 3, rgb.data());
    test::TempFolder folder;
    const std::string path = folder.file("lossless.png");
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    ASSERT_EQ(in->spec().width, 5);
    ASSERT_EQ(in->spec().height, 3);
    ASSERT_EQ(in->spec().nchannels, 3);
    std::vector<uint8_t> back(rgb.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data())) << in->geterror();
    EXPECT_EQ(back, rgb);
}

TEST(Encoders, JpegStartsWithJfif) {
    const std::vector<uint8_t> rgb = testPixels();
    const std::vector<uint8_t> jpeg = encodeJpeg(5, 3, rgb.data(), 95);
    ASSERT_GT(jpeg.size(), 11u);
    EXPECT_EQ(jpeg[0], 0xFF);
    EXPECT_EQ(jpeg[1], 0xD8);  // start of image
    EXPECT_EQ(std::string(jpeg.begin() + 6, jpeg.begin() + 10), "JFIF");
}

TEST(Encoders, LibraryErrorsBecomeExceptions) {
    // An empty image is an error in both libraries, raised deep inside them.
    const std::string png = messageOf([] { encodePng(0, 3, testPixels().data()); });
    EXPECT_EQ(png.rfind("PNG: ", 0), 0u) << png;
    EXPECT_GT(png.size(), 5u) << "libpng's reason is missing";
    const std::string jpeg = messageOf([] { encodeJpeg(0, 3, testPixels().data(), 95); });
    EXPECT_EQ(jpeg.rfind("JPEG: ", 0), 0u) << jpeg;
    EXPECT_GT(jpeg.size(), 6u) << "libjpeg's reason is missing";
}

}  // namespace
}  // namespace penumbra
