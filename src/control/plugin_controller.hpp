#pragma once
// controllers from shared libraries (controller.type plugin) and from python classes
// (controller.type python): the registry's two doors to code outside the project.
#include <memory>
#include <string>
#include <vector>

#include "amosclimb/sdk/controller.hpp"

namespace amosclimb {

// loads the library once per process; throws Error naming what is wrong with it
const amosclimb_controller_api& load_plugin(const std::string& path);
std::vector<sdk::ParamSpec> plugin_params(const std::string& path);
std::unique_ptr<sdk::Controller> make_plugin_controller(const std::string& path);

// what the python module (lib/amosclimb/libamosclimb_python.so, or the amosclimb python
// package itself) provides; errors are thrown as std::exception with a one-line message
struct PythonDoor {
  std::vector<sdk::ParamSpec> (*params)(const std::string& spec);
  std::unique_ptr<sdk::Controller> (*make)(const std::string& spec);
};
using PythonDoorFn = const PythonDoor* (*)();
#define AMOSCLIMB_PYTHON_DOOR "amosclimb_python_door_v1"

// the door used in this process: set by the python package, else the embedding module
void set_python_door(const PythonDoor* door);
// asks the class for its parameters; outside python in a forked child (no interpreter here)
std::vector<sdk::ParamSpec> python_params(const std::string& spec);
std::unique_ptr<sdk::Controller> make_python_controller(const std::string& spec);

}  // namespace amosclimb
