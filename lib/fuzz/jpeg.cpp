#include "fuzz/jpeg.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <jpeglib.h>
#include <stdexcept>

namespace slamfuse::fuzz {

namespace {

struct ErrorManager {
    jpeg_error_mgr base;
    std::jmp_buf jump;
};

void on_error(j_common_ptr info) {
    std::longjmp(reinterpret_cast<ErrorManager*>(info->err)->jump, 1);
}

J_COLOR_SPACE colour_space(const cv::Mat& m, bool rgb) {
    if (m.channels() == 1) return JCS_GRAYSCALE;
    return rgb ? JCS_RGB : JCS_EXT_BGR;
}

} // namespace

void jpeg_round_trip(const cv::Mat& src, cv::Mat& dst, int quality, bool rgb) {
    if (src.depth() != CV_8U || (src.channels() != 1 && src.channels() != 3))
        throw std::invalid_argument("jpeg needs 8-bit mono or 3-channel images");
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    {
        jpeg_compress_struct c{};
        ErrorManager err{};
        c.err = jpeg_std_error(&err.base);
        err.base.error_exit = on_error;
        if (setjmp(err.jump)) {
            jpeg_destroy_compress(&c);
            std::free(buffer);
            throw std::runtime_error("JPEG encoding failed");
        }
        jpeg_create_compress(&c);
        jpeg_mem_dest(&c, &buffer, &size);
        c.image_width = static_cast<JDIMENSION>(src.cols);
        c.image_height = static_cast<JDIMENSION>(src.rows);
        c.input_components = src.channels();
        c.in_color_space = colour_space(src, rgb);
        jpeg_set_defaults(&c);
        jpeg_set_quality(&c, quality, TRUE);
        jpeg_start_compress(&c, TRUE);
        while (c.next_scanline < c.image_height) {
            JSAMPROW row = const_cast<JSAMPROW>(src.ptr<std::uint8_t>(static_cast<int>(c.next_scanline)));
            jpeg_write_scanlines(&c, &row, 1);
        }
        jpeg_finish_compress(&c);
        jpeg_destroy_compress(&c);
    }
    dst.create(src.size(), src.type());
    jpeg_decompress_struct d{};
    ErrorManager err{};
    d.err = jpeg_std_error(&err.base);
    err.base.error_exit = on_error;
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&d);
        std::free(buffer);
        throw std::runtime_error("JPEG decoding failed");
    }
    jpeg_create_decompress(&d);
    jpeg_mem_src(&d, buffer, size);
    jpeg_read_header(&d, TRUE);
    d.out_color_space = colour_space(src, rgb);
    jpeg_start_decompress(&d);
    while (d.output_scanline < d.output_height) {
        JSAMPROW row = dst.ptr<std::uint8_t>(static_cast<int>(d.output_scanline));
        jpeg_read_scanlines(&d, &row, 1);
    }
    jpeg_finish_decompress(&d);
    jpeg_destroy_decompress(&d);
    std::free(buffer);
}

} // namespace slamfuse::fuzz
