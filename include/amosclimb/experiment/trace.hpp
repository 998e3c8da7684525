#pragma once
// a csv trace, one row per control step; written to FILE.tmp.PID beside it, fsync'd and renamed
// when complete (only onto a regular file or a new path); a failed run leaves no file.
#include <cstdio>
#include <string>
#include <vector>

namespace amosclimb {

class TraceWriter {
 public:
  TraceWriter(const std::string& path, const std::vector<std::string>& columns);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  void write(const std::vector<double>& row);
  // flushes and renames into place
  void close();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

}  // namespace amosclimb
