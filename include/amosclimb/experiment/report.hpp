#pragma once
// json views of models and results (nlohmann-json is used in src/experiment/json/ only).
#include <string>

#include "amosclimb/experiment/limit.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/robot_model.hpp"

namespace amosclimb {

std::string model_summary_json(const RobotModel& model);
std::string model_summary_text(const RobotModel& model);
std::string trial_result_json(const TrialResult& r, const std::string& scenario_name);
// femur plus tibia, averaged over the legs [m]
double mean_leg_length(const RobotModel& model);
// the result of `amosclimb limit` as json
std::string limit_result_json(const LimitResult& r, double leg_length_m);

}  // namespace amosclimb
