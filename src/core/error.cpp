#include "amosclimb/core/error.hpp"

#include <iostream>
#include <mutex>
#include <set>

namespace amosclimb {

std::string located(const std::string& file, int line, const std::string& message) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": error: " + message;
}

void warn_once(const std::string& line) {
  static std::mutex mutex;
  static std::set<std::string> said;
  const std::lock_guard<std::mutex> lock(mutex);
  if (said.insert(line).second) std::cerr << line << "\n";
}

}  // namespace amosclimb
