#include "yaml_text.hpp"

#include <cstdio>

namespace amosclimb::cli {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace amosclimb::cli
