// libjpeg behind encodeJpeg; see jpeg_encoder.h.
#include "image/jpeg_encoder.h"

// jpeglib.h uses size_t and FILE without including their headers.
#include <cstddef>
#include <cstdio>
#include <jpeglib.h>

#include <csetjmp>
#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

// libjpeg reports an error by calling error_exit, which must not return: onError records the
// message and jumps back to the setjmp in encodeInto. `base` comes first, because libjpeg hands
// back a pointer to it.
struct JpegErrors {
    jpeg_error_mgr base;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = "";
};

[[noreturn]] void onError(j_common_ptr cinfo) {
    JpegErrors* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    cinfo->err->format_message(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// A libjpeg destination that appends to a vector through a fixed chunk. `base` comes first,
// because libjpeg hands back a pointer to it.
struct VectorDestination {
    jpeg_destination_mgr base;
    std::vector<uint8_t>* out;
    JOCTET chunk[4096];
};

void startChunk(j_compress_ptr cinfo) {
    VectorDestination* dest = reinterpret_cast<VectorDestination*>(cinfo->dest);
    dest->base.next_output_byte = dest->chunk;
    dest->base.free_in_buffer = sizeof(dest->chunk);
}

boolean appendFullChunk(j_compress_ptr cinfo) {
    VectorDestination* dest = reinterpret_cast<VectorDestination*>(cinfo->dest);
    dest->out->insert(dest->out->end(), dest->chunk, dest->chunk + sizeof(dest->chunk));
    startChunk(cinfo);
    return TRUE;
}

void appendLastChunk(j_compress_ptr cinfo) {
    VectorDestination* dest = reinterpret_cast<VectorDestination*>(cinfo->dest);
    dest->out->insert(dest->out->end(), dest->chunk, dest->chunk + sizeof(dest->chunk) - dest->base.free_in_buffer);
}

// False (with the reason in errors) if libjpeg failed. Nothing in this frame has a destructor,
// so the longjmp from onError skips no cleanup.
bool encodeInto(std::vector<uint8_t>& out, int width, int height, const uint8_t* rgb, int quality,
                JpegErrors& errors) {
    VectorDestination dest{{}, &out, {}};
    dest.base.init_destination = startChunk;
    dest.base.empty_output_buffer = appendFullChunk;
    dest.base.term_destination = appendLastChunk;
    jpeg_compress_struct cinfo{};
    cinfo.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = onError;
    if (setjmp(errors.jump)) {
        jpeg_destroy_compress(&cinfo);
        return false;
    }
    jpeg_create_compress(&cinfo);
    cinfo.dest = &dest.base;
    cinfo.image_width = JDIMENSION(width);
    cinfo.image_height = JDIMENSION(height);
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, quality, TRUE);
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        // libjpeg's row type is not const, but compression only reads it.
        JSAMPROW row = const_cast<JSAMPROW>(rgb + size_t(cinfo.next_scanline) * size_t(width) * 3);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    return true;
}

}  // namespace

std::vector<uint8_t> encodeJpeg(int width, int height, const uint8_t* rgb, int quality) {
    std::vector<uint8_t> out;
    JpegErrors errors;
    if (!encodeInto(out, width, height, rgb, quality, errors))
        throw std::runtime_error(std::string("JPEG: ") + errors.message);
    return out;
}

}  // namespace penumbra
