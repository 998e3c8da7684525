#pragma once
// json views of models and results (nlohmann-json is used in src/experiment/json/ only).
#include <string>

#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/robot_model.hpp"

namespace amosclimb {

std::string model_summary_json(const RobotModel& model);
std::string model_summary_text(const RobotModel& model);
std::string trial_result_json(const TrialResult& r, const std::string& scenario_name);

}  // namespace amosclimb
