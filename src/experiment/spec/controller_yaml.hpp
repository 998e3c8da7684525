#pragma once
// controller.type, .plugin, .python, .state_dir and .params: the registry's keys of a scenario.
#include "amosclimb/control/controller.hpp"
#include "strict_reader.hpp"

namespace amosclimb {

// reads the controller's choice and checks controller.params against the schema the chosen
// controller declares (a plug-in is loaded, a python class imported to ask it)
void read_controller_choice(StrictMap& m, ControllerConfig& c);

}  // namespace amosclimb
