#pragma once
// the one setup-error type: thrown for bad files and values, caught at the command line.
#include <stdexcept>
#include <string>

namespace amosclimb {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// "file:line: error: message" (line omitted when 0)
std::string located(const std::string& file, int line, const std::string& message);

// prints a warning line to stderr, once per process for the same text
void warn_once(const std::string& line);

}  // namespace amosclimb
