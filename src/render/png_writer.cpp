// png encoding and decoding with libpng; errors come back through setjmp as a message.
#include "amosclimb/render/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports into this text, then jumps back to the setjmp point
void on_png_error(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text) *text = message;
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

struct WriteHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteHandles() { png_destroy_write_struct(&png, &info); }
};

struct ReadHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadHandles() { png_destroy_read_struct(&png, &info, nullptr); }
};

// libpng's row type is non-const even where it only reads
std::vector<png_bytep> row_pointers(const Image& image) {
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[y] = const_cast<png_bytep>(&image.rgb[static_cast<size_t>(y) * image.width * 3]);
  }
  return rows;
}

// no objects with destructors live in this frame, so the longjmp back here is safe
bool encode(png_structp png, png_infop info, std::FILE* f, const Image& image, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

// the header, with transforms that give 8-bit rgb whatever the file holds
bool decode_header(png_structp png, png_infop info, std::FILE* f, int* width, int* height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  *width = static_cast<int>(png_get_image_width(png, info));
  *height = static_cast<int>(png_get_image_height(png, info));
  return true;
}

bool decode_pixels(png_structp png, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

void check_image(const Image& image, const std::string& path) {
  const size_t want = static_cast<size_t>(image.width) * image.height * 3;
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != want) {
    throw Error(path + ": error: image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + " px has " + std::to_string(image.rgb.size()) +
                " bytes, expected " + std::to_string(want));
  }
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  check_image(image, path);
  const std::string tmp = path + ".tmp";
  File f(std::fopen(tmp.c_str(), "wb"));
  if (!f) throw Error(tmp + ": error: cannot write: " + std::strerror(errno));
  std::string message;
  WriteHandles h;
  h.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.png || !h.info) throw Error(tmp + ": error: cannot start libpng");
  std::vector<png_bytep> rows = row_pointers(image);
  const bool ok = encode(h.png, h.info, f.get(), image, rows.data());
  const bool closed = std::fclose(f.release()) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error(tmp + ": error: png write failed" + (message.empty() ? "" : ": " + message));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw Error(path + ": error: cannot rename from " + tmp + ": " + std::strerror(errno));
  }
}

Image read_png(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw Error(path + ": error: cannot read: " + std::strerror(errno));
  std::string message;
  ReadHandles h;
  h.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.png || !h.info) throw Error(path + ": error: cannot start libpng");
  const auto fail = [&] {
    throw Error(path + ": error: not a readable png" + (message.empty() ? "" : ": " + message));
  };
  Image image;
  if (!decode_header(h.png, h.info, f.get(), &image.width, &image.height)) fail();
  image.rgb.resize(static_cast<size_t>(image.width) * image.height * 3);
  std::vector<png_bytep> rows = row_pointers(image);
  if (!decode_pixels(h.png, rows.data())) fail();
  return image;
}

}  // namespace amosclimb
