#include "live/png_file.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace sticky::live {

namespace {
// Everything libpng needs to be freed on every path, including its longjmp on error.
struct PngOut {
  std::FILE* f = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngOut() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    if (f) std::fclose(f);
  }
};
}  // namespace

void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("screenshot " + path + ": empty picture");
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[static_cast<size_t>(y)] =
        const_cast<png_bytep>(rgb + static_cast<size_t>(y) * static_cast<size_t>(width) * 3);
  bool failed = false;
  {
    PngOut o;
    o.f = std::fopen(path.c_str(), "wb");
    if (!o.f) throw std::runtime_error("screenshot " + path + ": " + std::strerror(errno));
    o.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (o.png) o.info = png_create_info_struct(o.png);
    if (!o.png || !o.info) throw std::runtime_error("screenshot " + path + ": libpng could not start");
    if (setjmp(png_jmpbuf(o.png))) {
      failed = true;
    } else {
      png_init_io(o.png, o.f);
      png_set_compression_level(o.png, 1);  // fast: the window waits for it
      png_set_IHDR(o.png, o.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                   PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_write_info(o.png, o.info);
      png_write_image(o.png, rows.data());
      png_write_end(o.png, nullptr);
    }
    if (!failed && std::fflush(o.f) != 0) failed = true;
  }
  if (failed) throw std::runtime_error("screenshot " + path + ": write failed");
}

}  // namespace sticky::live
