// amosclimb model PATH.urdf [--json]: the model summary.
#include <iostream>

#include "amosclimb/experiment/report.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "commands.hpp"

namespace amosclimb::cli {

Action add_model_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("model", "print the robot model summary of a URDF");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("urdf", *path, "the URDF file")->required();
  cmd->add_flag("--json", *json, "print JSON");
  return [path, json] {
    const RobotModel model = load_urdf(*path);
    std::cout << (*json ? model_summary_json(model) + "\n" : model_summary_text(model));
    return 0;
  };
}

}  // namespace amosclimb::cli
