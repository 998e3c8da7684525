#include "amosclimb/render/png_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "amosclimb/core/error.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

Image gradient(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.rgb.push_back(static_cast<std::uint8_t>(x * 7));
      img.rgb.push_back(static_cast<std::uint8_t>(y * 5));
      img.rgb.push_back(static_cast<std::uint8_t>((x ^ y) & 0xff));
    }
  }
  return img;
}

// width and height straight from the ihdr chunk
void header_size(const std::string& bytes, int& w, int& h) {
  const auto be = [&](size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  w = static_cast<int>(be(16));
  h = static_cast<int>(be(20));
}

TEST(PngWriter, RoundTripKeepsSizeAndPixels) {
  const std::string dir = test::temp_dir("png_round_trip");
  const Image img = gradient(37, 23);
  write_png(img, dir + "/a.png");
  const Image back = read_png(dir + "/a.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_TRUE(back.rgb == img.rgb);
}

TEST(PngWriter, FileIsAPngOfTheAskedSize) {
  const std::string dir = test::temp_dir("png_header");
  write_png(gradient(320, 240), dir + "/b.png");
  const std::string bytes = test::read_file(dir + "/b.png");
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  int w = 0, h = 0;
  header_size(bytes, w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  EXPECT_FALSE(std::filesystem::exists(dir + "/b.png.tmp"));
}

TEST(PngWriter, UnwritablePathIsAnError) {
  try {
    write_png(gradient(4, 4), "/nonexistent_dir/x.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent_dir/x.png: error: cannot write the file (No such file", 0), 0u)
        << e.what();
  }
}

TEST(PngWriter, ImageOfWrongByteCountIsAnError) {
  Image img = gradient(4, 4);
  img.rgb.pop_back();
  EXPECT_THROW(write_png(img, test::temp_dir("png_bad") + "/c.png"), Error);
}

TEST(PngWriter, ReadingANonPngIsAnError) {
  const std::string dir = test::temp_dir("png_not");
  test::write_file(dir + "/x.png", "not a png at all");
  try {
    read_png(dir + "/x.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("error: not a readable png"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace amosclimb
