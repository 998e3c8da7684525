#include "amosclimb/core/error.hpp"

namespace amosclimb {

std::string located(const std::string& file, int line, const std::string& message) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": error: " + message;
}

}  // namespace amosclimb
