#include "amosclimb/experiment/report.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

namespace amosclimb {
namespace {

// the legs present in the model, by their TC joints
std::vector<std::string> leg_names(const RobotModel& model) {
  std::vector<std::string> legs;
  for (const auto& j : model.joints) {
    const auto pos = j.name.rfind("_TC");
    if (pos != std::string::npos && pos + 3 == j.name.size()) legs.push_back(j.name.substr(0, pos));
  }
  return legs;
}

double mean_leg_length(const RobotModel& model) {
  const auto legs = leg_names(model);
  double sum = 0.0;
  for (const auto& l : legs) sum += model.leg_length(l);
  return legs.empty() ? 0.0 : sum / legs.size();
}

}  // namespace

std::string model_summary_json(const RobotModel& model) {
  nlohmann::json j;
  j["name"] = model.name;
  j["total_mass_kg"] = model.total_mass();
  j["links"] = nlohmann::json::array();
  for (const auto& l : model.links) j["links"].push_back({{"name", l.name}, {"mass_kg", l.mass}});
  j["actuated_joints"] = model.joints.size();
  j["joints"] = nlohmann::json::array();
  for (const auto& jt : model.joints) {
    j["joints"].push_back({{"name", jt.name},
                           {"type", "revolute"},
                           {"lower", jt.lower},
                           {"upper", jt.upper},
                           {"effort", jt.effort},
                           {"velocity", jt.velocity}});
  }
  j["sensors"] = nlohmann::json::array();
  for (const auto& s : model.sensors) {
    j["sensors"].push_back(
        {{"name", s.name}, {"type", to_string(s.type)}, {"parent", model.links[s.link].name}});
  }
  j["leg_length_m"] = mean_leg_length(model);
  return j.dump(2);
}

std::string model_summary_text(const RobotModel& model) {
  std::ostringstream o;
  o << "model " << model.name << " (" << model.source << ")\n";
  o << "  links: " << model.links.size() << ", total mass " << model.total_mass() << " kg\n";
  o << "  actuated joints: " << model.joints.size() << "\n";
  for (const auto& j : model.joints) {
    o << "    " << j.name << "  [" << j.lower << ", " << j.upper << "] rad  effort " << j.effort
      << " N m  velocity " << j.velocity << " rad/s\n";
  }
  o << "  sensors: " << model.sensors.size() << "\n";
  for (const auto& s : model.sensors) {
    o << "    " << s.name << "  " << to_string(s.type) << " on " << model.links[s.link].name
      << "\n";
  }
  o << "  leg length: " << mean_leg_length(model) << " m\n";
  return o.str();
}

std::string trial_result_json(const TrialResult& r, const std::string& scenario_name) {
  nlohmann::json j;
  j["scenario"] = scenario_name;
  j["outcome"] = to_string(r.outcome);
  if (!r.message.empty()) j["message"] = r.message;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["seed"] = r.seed;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  j["steps"] = r.steps;
  j["max_torque_ratio"] = r.max_torque_ratio;
  j["max_torque_joint"] = r.max_torque_joint;
  j["max_stop_torque_ratio"] = r.max_stop_torque_ratio;
  j["max_stop_torque_joint"] = r.max_stop_torque_joint;
  j["max_joint_power_w"] = r.max_joint_power_w;
  j["max_drive_power_w"] = r.max_drive_power_w;
  j["foot_friction_p95"] = r.foot_friction_p95;
  j["foot_friction_max"] = r.foot_friction_max;
  j["trunk_height_m"] = r.trunk_height_m;
  j["trunk_height_drift_m"] = r.trunk_height_drift_m;
  j["max_foot_sink_m"] = r.max_foot_sink_m;
  j["trunk_touched_ground"] = r.trunk_touched_ground;
  j["all_feet_contact_fraction"] = r.all_feet_contact_fraction;
  j["distance_m"] = r.distance_m;
  j["lateral_drift_m"] = r.lateral_drift_m;
  j["heading_change_deg"] = r.heading_change_deg;
  j["mean_speed_mps"] = r.mean_speed_mps;
  j["time_to_climb_s"] = r.time_to_climb_s;
  j["max_pitch_deg"] = r.max_pitch_deg;
  j["max_body_angle_deg"] = r.max_body_angle_deg;
  j["max_backbone_deg"] = r.max_backbone_deg;
  j["com_elevation_m"] = r.com_elevation_m;
  j["final_pose"] = r.final_pose;
  j["profile_s"] = {{"collision", r.profile_collision_s},
                    {"solver", r.profile_solver_s},
                    {"sensors", r.profile_sensors_s},
                    {"controller", r.profile_controller_s},
                    {"observer", r.profile_observer_s}};
  return j.dump(2);
}

}  // namespace amosclimb
