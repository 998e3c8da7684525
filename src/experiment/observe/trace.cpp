#include "amosclimb/experiment/trace.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

// only a regular file (or nothing) may be replaced: never a fifo, device, link or directory
void check_target(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode))
    throw Error(located(path, 0,
                        "is not a regular file; the trace is written only onto a "
                        "regular file or a new path"));
}

}  // namespace

TraceWriter::TraceWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
  check_target(path);
  const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(located(path, 0, "cannot write the trace file"));
  file_ = ::fdopen(fd, "w");
  if (!file_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    throw Error(located(path, 0, "cannot write the trace file"));
  }
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fputs(columns[i].c_str(), file_);
    std::fputc(i + 1 < columns.size() ? ',' : '\n', file_);
  }
}

TraceWriter::~TraceWriter() {
  if (file_) {
    std::fclose(file_);
    ::unlink(tmp_.c_str());
  }
}

void TraceWriter::write(const std::vector<double>& row) {
  for (size_t i = 0; i < row.size(); ++i) {
    std::fprintf(file_, "%.7g%c", row[i], i + 1 < row.size() ? ',' : '\n');
  }
}

void TraceWriter::close() {
  if (!file_) return;
  bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  ok = std::fclose(file_) == 0 && ok;
  file_ = nullptr;
  if (ok) {
    check_target(path_);  // nothing may have taken its place meanwhile
    ok = std::rename(tmp_.c_str(), path_.c_str()) == 0;
  }
  if (!ok) {
    ::unlink(tmp_.c_str());
    throw Error(located(path_, 0, "cannot finish the trace file"));
  }
}

}  // namespace amosclimb
