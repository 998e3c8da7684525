#include "amosclimb/experiment/report.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "amosclimb/model/robot_layout.hpp"
#include "result_json.hpp"

namespace amosclimb {

double mean_leg_length(const RobotModel& model) {
  return RobotLayout::find(model).mean_leg_length(model);
}

std::string limit_result_json(const LimitResult& r, double leg_length_m) {
  nlohmann::json j;
  j["trials"] = r.trials;
  j["rounds"] = r.rounds;
  j["converged"] = r.converged;
  j["note"] = r.note;
  j["leg_length_m"] = leg_length_m;
  j["search_range_m"] = {r.lo_m, r.hi_m};
  j["fit"] = {{"valid", r.fit.valid},
              {"centre_m", r.fit.centre_m},
              {"b0", r.fit.b0},
              {"b1_per_cm", r.fit.b1},
              {"cov", {r.fit.cov00, r.fit.cov01, r.fit.cov11}}};
  j["estimates"] = nlohmann::json::array();
  for (const auto& e : r.estimates) {
    j["estimates"].push_back({{"target", e.target},
                              {"height_m", e.height_m},
                              {"ci95_m", {e.interval.lo, e.interval.hi}},
                              {"percent_of_leg_length", 100 * e.height_m / leg_length_m}});
  }
  j["counts"] = nlohmann::json::array();
  for (const auto& c : r.counts) {
    j["counts"].push_back(
        {{"height_m", c.height_m}, {"successes", c.successes}, {"trials", c.trials}});
  }
  return j.dump(2) + "\n";
}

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
  nlohmann::json j = result_to_json(r);
  j["scenario"] = scenario_name;
  return j.dump(2);
}

}  // namespace amosclimb
