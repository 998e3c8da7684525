#include "yaml_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "amosclimb/core/error.hpp"

namespace amosclimb::cli {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::uint64_t parse_seed(const std::string& option, const std::string& text) {
  errno = 0;
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  const std::uint64_t seed = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE)
    throw Error(option + " " + text + ": error: must be a whole number from 0 to " +
                "18446744073709551615");
  return seed;
}

}  // namespace amosclimb::cli
