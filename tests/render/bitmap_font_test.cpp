#include "render/bitmap_font.hpp"

#include <gtest/gtest.h>

#include <bitset>

namespace amosclimb::render {
namespace {

Image blank(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  return img;
}

int lit(const Image& img) {
  int n = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) n += img.rgb[i] > 0;
  return n;
}

TEST(BitmapFont, LowercaseMapsToUppercase) {
  EXPECT_EQ(glyph('t'), glyph('T'));
  EXPECT_NE(glyph('T'), glyph('S'));
}

TEST(BitmapFont, SpaceIsEmptyAndUnknownIsABox) {
  for (auto row : glyph(' ')) EXPECT_EQ(row, 0);
  EXPECT_EQ(glyph('~')[0], 0b11111);
  EXPECT_EQ(glyph('~')[3], 0b10001);
}

TEST(BitmapFont, EveryNeededCharacterHasAGlyph) {
  const auto unknown = glyph('~');
  for (char c : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.:=-")) {
    EXPECT_NE(glyph(c), unknown) << c;
  }
}

TEST(BitmapFont, DrawsOnePixelPerSetBitAtScaleOne) {
  Image img = blank(20, 10);
  draw_text(img, 0, 0, "1", 1, Rgb{1, 1, 1});
  int bits = 0;
  for (auto row : glyph('1')) bits += static_cast<int>(std::bitset<8>(row).count());
  EXPECT_EQ(lit(img), bits);
}

TEST(BitmapFont, ScaleMultipliesTheArea) {
  Image a = blank(40, 40), b = blank(40, 40);
  draw_text(a, 0, 0, "8", 1, Rgb{1, 1, 1});
  draw_text(b, 0, 0, "8", 3, Rgb{1, 1, 1});
  EXPECT_EQ(lit(b), 9 * lit(a));
}

TEST(BitmapFont, ClipsAtTheBorder) {
  Image img = blank(8, 4);
  draw_text(img, -2, -2, "T=1.0\nWW", 2, Rgb{1, 0, 0});
  EXPECT_GT(lit(img), 0);
}

}  // namespace
}  // namespace amosclimb::render
