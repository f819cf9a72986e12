// libpng behind encodePng; see png_encoder.h.
#include "image/png_encoder.h"

#include <png.h>
#include <zlib.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

// libpng reports an error by calling onError, which must not return: it records the message
// and jumps back to the setjmp in encodeInto.
struct PngErrors {
    char message[256] = "";
};

[[noreturn]] void onError(png_structp png, png_const_charp text) {
    PngErrors* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::strncpy(errors->message, text, sizeof(errors->message) - 1);
    png_longjmp(png, 1);
}

// Warnings concern unusual settings we do not make; the file is written as asked.
void onWarning(png_structp, png_const_charp) {}

void append(png_structp png, png_bytep data, size_t size) {
    std::vector<uint8_t>* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + size);
}

// Output goes to memory, so there is nothing to flush.
void flush(png_structp) {}

// False (with the reason in errors) if libpng failed. Nothing in this frame has a destructor,
// so the longjmp from onError skips no cleanup.
bool encodeInto(std::vector<uint8_t>& out, int width, int height, const uint8_t* rgb, PngErrors& errors) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    if (!png) {
        std::strcpy(errors.message, "cannot create a PNG writer");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        std::strcpy(errors.message, "cannot create a PNG writer");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &out, append, flush);
    // libpng would pick Z_FILTERED for filtered rows; zlib's default strategy is what
    // OpenImageIO used, and it is 0.6-2.2 % smaller on the shipped scenes' previews.
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) png_write_row(png, rgb + size_t(y) * size_t(width) * 3);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::vector<uint8_t> encodePng(int width, int height, const uint8_t* rgb) {
    std::vector<uint8_t> out;
    PngErrors errors;
    if (!encodeInto(out, width, height, rgb, errors)) throw std::runtime_error(std::string("PNG: ") + errors.message);
    return out;
}

}  // namespace penumbra
