#include "amosclimb/core/file_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

std::string size_text(std::size_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// "" for a regular file, else why it is refused
std::string refusal(const struct stat& st, const std::string& kind) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "cannot open " + kind + ": it is a directory";
  return "cannot read " + kind + ": it is " + kind_of(st.st_mode) + ", not a regular file";
}

// closes its descriptor on every path
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void check_regular_file(const std::string& path, const std::string& kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // opening it says what is wrong
  const std::string why = refusal(st, kind);
  if (!why.empty()) throw Error(located(path, 0, why));
}

std::string read_file_bounded(const std::string& path, const std::string& kind,
                              std::size_t max_bytes, const std::string& too_large_why) {
  // a fifo, device or socket is refused before it is opened, and again after (a swap between)
  check_regular_file(path, kind);
  const Fd in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (in.fd < 0) throw Error(located(path, 0, "cannot open " + kind));
  struct stat st {};
  if (::fstat(in.fd, &st) != 0 || !refusal(st, kind).empty())
    throw Error(located(path, 0, refusal(st, kind)));
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(in.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw Error(located(path, 0, "cannot read " + kind + " (" + std::strerror(errno) + ")"));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes)
      throw Error(
          located(path, 0, "is larger than " + size_text(max_bytes) + " (" + too_large_why + ")"));
  }
  return text;
}

std::string output_name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > 255) return "is longer than 255 bytes";
  if (name.find('/') != std::string::npos || name.find('\0') != std::string::npos)
    return "must be a file name, without '/'";
  if (name.find("..") != std::string::npos) return "must not contain '..'";
  if (name[0] == '-') return "must not start with '-' (it would read as an option)";
  if (has_protocol_prefix(name)) return "must not start with a protocol prefix like 'pipe:'";
  return "";
}

bool has_protocol_prefix(const std::string& path) {
  // "pipe:", "file:", "http:" ...: letters, digits, '+', '-', '.' then a colon, before any '/'
  const auto colon = path.find(':');
  if (colon == std::string::npos || colon == 0) return false;
  if (path.find('/') < colon) return false;
  for (size_t i = 0; i < colon; ++i) {
    const char c = path[i];
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.')
      return false;
  }
  return std::isalpha(static_cast<unsigned char>(path[0])) != 0;
}

}  // namespace amosclimb
