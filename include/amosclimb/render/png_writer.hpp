#pragma once
// the only door to libpng and libdeflate: rgb images to and from png files.
#include <string>

#include "amosclimb/render/renderer.hpp"

namespace amosclimb {

// writes path.tmp (libdeflate level 1, no row filter) and renames it onto path, so a reader
// never sees half a file; throws amosclimb::Error on failure
void write_png(const Image& image, const std::string& path);

// reads an 8-bit rgb png back (for checks and tests); throws amosclimb::Error
Image read_png(const std::string& path);

}  // namespace amosclimb
