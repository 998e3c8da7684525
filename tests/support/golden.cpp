#include "golden.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace amosclimb::test {

std::uint64_t hash_doubles(const std::vector<double>& values) {
  std::uint64_t h = 1469598103934665603ull;
  for (double v : values) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
  return h;
}

std::string read_golden(const std::string& name) {
  std::ifstream in(source_path("tests/golden/" + name), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool updating_golden() {
  const char* v = std::getenv("AMOSCLIMB_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

void write_golden(const std::string& name, const std::string& text) {
  std::ofstream(source_path("tests/golden/" + name), std::ios::binary) << text;
}

}  // namespace amosclimb::test
