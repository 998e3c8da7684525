// the door to python controllers: the amosclimb python package sets it; elsewhere the
// embedding module is loaded (lib/amosclimb/libamosclimb_python.so) in the trial's own process.
// the process that plans a sweep asks for a class's parameters in a forked child, so no
// interpreter is ever started before the workers fork.
#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "plugin_controller.hpp"

namespace amosclimb {
namespace {

const PythonDoor* g_door = nullptr;

std::string module_path() {
  if (const char* v = std::getenv("AMOSCLIMB_PYTHON_MODULE"); v && *v) return v;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto dir = ec ? std::filesystem::path(".") : exe.parent_path();
  return (dir / ".." / "lib" / "amosclimb" / "libamosclimb_python.so").lexically_normal().string();
}

const PythonDoor& embedding_door() {
  if (g_door) return *g_door;
  const std::string path = module_path();
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!lib) {
    throw Error("controller.type python needs the python module " + path + ": " +
                std::string(dlerror()));
  }
  const auto fn = reinterpret_cast<PythonDoorFn>(dlsym(lib, AMOSCLIMB_PYTHON_DOOR));
  if (!fn) throw Error(path + " has no entry point " AMOSCLIMB_PYTHON_DOOR);
  g_door = fn();
  return *g_door;
}

// one tab-separated line per parameter, or "!message"
std::string encode(const std::vector<sdk::ParamSpec>& specs) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& p : specs)
    out << p.name << '\t' << p.fallback << '\t' << p.min << '\t' << p.max << '\t' << p.unit
        << '\t' << p.meaning << '\n';
  return out.str();
}

std::vector<sdk::ParamSpec> decode(const std::string& text) {
  if (!text.empty() && text[0] == '!') throw Error(text.substr(1));
  std::vector<sdk::ParamSpec> specs;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    sdk::ParamSpec p;
    std::string f, lo, hi;
    std::getline(row, p.name, '\t');
    std::getline(row, f, '\t');
    std::getline(row, lo, '\t');
    std::getline(row, hi, '\t');
    std::getline(row, p.unit, '\t');
    std::getline(row, p.meaning);
    p.fallback = std::stod(f);
    p.min = std::stod(lo);
    p.max = std::stod(hi);
    specs.push_back(p);
  }
  return specs;
}

// runs the import in a child process and reads its answer through a pipe
std::vector<sdk::ParamSpec> probe_in_child(const std::string& spec) {
  int fds[2];
  if (pipe(fds) != 0) throw Error("controller.python: cannot make a pipe");
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("controller.python: cannot fork");
  if (pid == 0) {
    close(fds[0]);
    std::string answer;
    try {
      answer = encode(embedding_door().params(spec));
    } catch (const std::exception& e) {
      answer = std::string("!") + e.what();
    }
    size_t done = 0;
    while (done < answer.size()) {
      const ssize_t n = write(fds[1], answer.data() + done, answer.size() - done);
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("controller.python '" + spec + "': the import crashed");
  return decode(text);
}

}  // namespace

void set_python_door(const PythonDoor* door) {
  g_door = door;
}

std::vector<sdk::ParamSpec> python_params(const std::string& spec) {
  static std::map<std::string, std::vector<sdk::ParamSpec>> known;
  if (auto it = known.find(spec); it != known.end()) return it->second;
  if (spec.empty()) throw Error("controller.type python needs controller.python: module:Class");
  std::vector<sdk::ParamSpec> specs;
  if (g_door) {
    try {
      specs = g_door->params(spec);
    } catch (const std::exception& e) {
      throw Error(e.what());
    }
  } else {
    specs = probe_in_child(spec);
  }
  return known[spec] = specs;
}

std::unique_ptr<sdk::Controller> make_python_controller(const std::string& spec) {
  try {
    return embedding_door().make(spec);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(e.what());
  }
}

}  // namespace amosclimb
