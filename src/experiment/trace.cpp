#include "amosclimb/experiment/trace.hpp"

#include <cstdio>

#include "amosclimb/core/error.hpp"

namespace amosclimb {

TraceWriter::TraceWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), tmp_(path + ".tmp") {
  file_ = std::fopen(tmp_.c_str(), "w");
  if (!file_) throw Error(located(path, 0, "cannot write the trace file"));
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fputs(columns[i].c_str(), file_);
    std::fputc(i + 1 < columns.size() ? ',' : '\n', file_);
  }
}

TraceWriter::~TraceWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void TraceWriter::write(const std::vector<double>& row) {
  for (size_t i = 0; i < row.size(); ++i) {
    std::fprintf(file_, "%.7g%c", row[i], i + 1 < row.size() ? ',' : '\n');
  }
}

void TraceWriter::close() {
  if (!file_) return;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    throw Error(located(path_, 0, "cannot finish the trace file"));
  }
}

}  // namespace amosclimb
