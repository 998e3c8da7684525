#pragma once
// a built-in 5x7 bitmap font drawn straight into an image (no font library).
#include <array>
#include <cstdint>
#include <string>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb::render {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;  // columns per character, spacing included
constexpr int kLineAdvance = 9;   // rows per line, spacing included

// rows top to bottom, bit 4 the leftmost column; lowercase maps to uppercase, unknown
// characters to a hollow box
const std::array<std::uint8_t, kGlyphHeight>& glyph(char c);

// draws text with its top-left corner at (x, y), each font pixel scale x scale image pixels;
// '\n' starts a new line; clipped at the image border
void draw_text(Image& image, int x, int y, const std::string& text, int scale, const Rgb& colour);

}  // namespace amosclimb::render
