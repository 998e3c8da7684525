#include "render_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "amosclimb/core/error.hpp"
#include "install_paths.hpp"

namespace amosclimb::cli {

std::unique_ptr<FrameSink> load_frame_sink(const RobotModel& model, const FrameSinkConfig& config) {
  const std::string path = render_module();
  // kept loaded for the life of the process: the sink's code lives there
  static void* handle = nullptr;
  if (!handle) handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error(located(path, 0, std::string("cannot load the renderer module: ") + dlerror()));
  using Create = FrameSink* (*)(const RobotModel&, const FrameSinkConfig&);
  auto create = reinterpret_cast<Create>(dlsym(handle, "amosclimb_create_frame_sink"));
  if (!create)
    throw Error(located(path, 0, "the renderer module has no amosclimb_create_frame_sink"));
  return std::unique_ptr<FrameSink>(create(model, config));
}

}  // namespace amosclimb::cli
