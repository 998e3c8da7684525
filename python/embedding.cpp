// lib/amosclimb/libamosclimb_python.so: python controllers in a process that is not python
// (an amosclimb sweep's worker); loaded by the controller registry, never by python itself.
#include <pybind11/embed.h>

#include "control/plugin_controller.hpp"
#include "python_controller.hpp"

namespace amosclimb {

void ensure_interpreter() {
  // started once in the trial's process and left to the process's exit
  if (!Py_IsInitialized()) pybind11::initialize_interpreter();
}

}  // namespace amosclimb

extern "C" __attribute__((visibility("default"))) const amosclimb::PythonDoor*
amosclimb_python_door_v1() {
  static const amosclimb::PythonDoor door{amosclimb::python_class_params,
                                          amosclimb::make_python_class_controller};
  return &door;
}
