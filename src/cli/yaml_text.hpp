#pragma once
// command-line values turned into `--set` overrides.
#include <cstdint>
#include <string>

namespace amosclimb::cli {

// a number as yaml text, with every digit (std::to_string keeps only six decimals)
std::string exact(double v);

// a seed given on the command line: any uint64, in decimal digits only (no sign, no exponent)
std::uint64_t parse_seed(const std::string& option, const std::string& text);

}  // namespace amosclimb::cli
