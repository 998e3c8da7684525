#pragma once
// command-line values turned into `--set` overrides.
#include <string>

namespace amosclimb::cli {

// a number as yaml text, with every digit (std::to_string keeps only six decimals)
std::string exact(double v);

}  // namespace amosclimb::cli
