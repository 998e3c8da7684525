#pragma once
// python controllers behind the sdk interface (see python_controller.cpp)
#include <memory>
#include <string>
#include <vector>

#include "amosclimb/sdk/controller.hpp"

namespace amosclimb {

// starts the interpreter if this process has none (the embedding module); a no-op in python
void ensure_interpreter();
std::vector<sdk::ParamSpec> python_class_params(const std::string& spec);
std::unique_ptr<sdk::Controller> make_python_class_controller(const std::string& spec);
// a python error as one line: its message without the traceback
std::string python_one_line(std::string text);

}  // namespace amosclimb
