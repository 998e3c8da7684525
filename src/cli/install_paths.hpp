#pragma once
// where the program's companions live, relative to the binary (no build path compiled in):
// PREFIX/bin/amosclimb, PREFIX/lib/amosclimb/libamosclimb_render.so,
// PREFIX/share/amosclimb/scripts/; the build tree has the same layout.
#include <string>

namespace amosclimb::cli {

std::string executable_dir();
std::string scripts_dir();    // $AMOSCLIMB_SCRIPTS_DIR, else beside the binary
std::string render_module();  // $AMOSCLIMB_RENDER_MODULE, else beside the binary

}  // namespace amosclimb::cli
