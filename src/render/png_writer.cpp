// png files: written as chunks around a libdeflate zlib stream, read with libpng (whose errors
// come back through setjmp as a message).
#include "amosclimb/render/png_writer.hpp"

#include <libdeflate.h>
#include <png.h>

#include <array>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/results.hpp"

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

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// level 1: the fastest; each thread keeps its own compressor (about 0.5 MB)
libdeflate_compressor* compressor() {
  thread_local std::unique_ptr<libdeflate_compressor, CompressorFree> c(
      libdeflate_alloc_compressor(1));
  if (!c) throw Error("png: error: cannot allocate a libdeflate compressor");
  return c.get();
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// length, type, data, crc of type and data
void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::uint8_t* data,
               size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

// the rows, each behind its filter byte (0: none), as one zlib stream
std::vector<std::uint8_t> compressed_rows(const Image& image) {
  const size_t row = static_cast<size_t>(image.width) * 3;
  std::vector<std::uint8_t> raw(static_cast<size_t>(image.height) * (row + 1), 0);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&raw[y * (row + 1) + 1], &image.rgb[y * row], row);
  libdeflate_compressor* c = compressor();
  std::vector<std::uint8_t> z(libdeflate_zlib_compress_bound(c, raw.size()));
  const size_t n = libdeflate_zlib_compress(c, raw.data(), raw.size(), z.data(), z.size());
  if (n == 0) throw Error("png: error: libdeflate could not compress the rows");
  z.resize(n);
  return z;
}

// the whole file in memory: signature, IHDR (8-bit rgb), IDAT, IEND
std::vector<std::uint8_t> png_bytes(const Image& image) {
  static constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                             '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // depth, rgb, deflate, filters, no interlace
  const std::vector<std::uint8_t> z = compressed_rows(image);
  std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end());
  out.reserve(z.size() + 64);
  put_chunk(out, "IHDR", header.data(), header.size());
  put_chunk(out, "IDAT", z.data(), z.size());
  put_chunk(out, "IEND", nullptr, 0);
  return out;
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
  const std::vector<std::uint8_t> bytes = png_bytes(image);
  // through a fresh temporary beside it (never a planted link), then renamed
  write_atomically(path, std::string(bytes.begin(), bytes.end()));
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
