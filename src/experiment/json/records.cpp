// trial records and summaries as json (nlohmann-json lives in this folder only).
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/sweep.hpp"

namespace amosclimb {

std::string record_to_json(const TrialRecord& r) {
  nlohmann::json j;
  j["id"] = r.id;
  j["index"] = r.index;
  j["height_m"] = r.height_m;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["outcome"] = to_string(r.outcome);
  j["message"] = r.message;
  j["reason"] = r.reason;
  j["time_to_climb_s"] = r.time_to_climb_s;
  j["max_pitch_deg"] = r.max_pitch_deg;
  j["max_backbone_deg"] = r.max_backbone_deg;
  j["com_elevation_m"] = r.com_elevation_m;
  j["max_torque_ratio"] = r.max_torque_ratio;
  j["max_torque_joint"] = r.max_torque_joint;
  j["max_stop_torque_ratio"] = r.max_stop_torque_ratio;
  j["max_joint_power_w"] = r.max_joint_power_w;
  j["max_drive_power_w"] = r.max_drive_power_w;
  j["foot_friction_p95"] = r.foot_friction_p95;
  j["foot_friction_max"] = r.foot_friction_max;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  j["final_pose"] = r.final_pose;
  j["overrides"] = r.overrides;
  j["config_hash"] = r.config_hash;
  j["version"] = r.version;
  return j.dump(1) + "\n";
}

TrialRecord record_from_json(const std::string& text, const std::string& source) {
  try {
    const auto j = nlohmann::json::parse(text);
    TrialRecord r;
    r.id = j.at("id").get<std::string>();
    r.index = j.at("index").get<int>();
    r.height_m = j.at("height_m").get<double>();
    r.trial = j.at("trial").get<int>();
    r.seed = j.at("seed").get<std::uint64_t>();
    if (!outcome_from_string(j.at("outcome").get<std::string>(), r.outcome)) {
      throw Error(
          located(source, 0, "unknown outcome '" + j.at("outcome").get<std::string>() + "'"));
    }
    r.message = j.value("message", "");
    r.reason = j.value("reason", "");
    r.time_to_climb_s = j.value("time_to_climb_s", -1.0);
    r.max_pitch_deg = j.value("max_pitch_deg", 0.0);
    r.max_backbone_deg = j.value("max_backbone_deg", 0.0);
    r.com_elevation_m = j.value("com_elevation_m", 0.0);
    r.max_torque_ratio = j.value("max_torque_ratio", 0.0);
    r.max_torque_joint = j.value("max_torque_joint", "");
    r.max_stop_torque_ratio = j.value("max_stop_torque_ratio", 0.0);
    r.max_joint_power_w = j.value("max_joint_power_w", 0.0);
    r.max_drive_power_w = j.value("max_drive_power_w", 0.0);
    r.foot_friction_p95 = j.value("foot_friction_p95", 0.0);
    r.foot_friction_max = j.value("foot_friction_max", 0.0);
    r.sim_time_s = j.value("sim_time_s", 0.0);
    r.wall_time_s = j.value("wall_time_s", 0.0);
    r.real_time_factor = j.value("real_time_factor", 0.0);
    r.final_pose = j.value("final_pose", std::vector<double>{});
    r.overrides = j.value("overrides", std::vector<std::string>{});
    r.config_hash = j.value("config_hash", "");
    r.version = j.value("version", "");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw Error(located(source, 0, std::string("bad trial record: ") + e.what()));
  }
}

std::string summary_to_json(const SweepSummary& s) {
  nlohmann::json j;
  j["experiment"] = s.experiment;
  j["config_hash"] = s.config_hash;
  j["heights"] = nlohmann::json::array();
  for (const auto& h : s.heights) {
    j["heights"].push_back({{"height_m", h.height_m},
                            {"trials", h.trials},
                            {"successes", h.successes},
                            {"rate", h.rate},
                            {"wilson95", {h.wilson_lo, h.wilson_hi}},
                            {"outcomes", h.outcomes},
                            {"paper_rate", h.paper_rate}});
  }
  return j.dump(2) + "\n";
}

std::string sweep_meta_to_json(const SweepMeta& m) {
  const nlohmann::json j{{"experiment", m.experiment},
                         {"scenario", m.scenario},
                         {"config_hash", m.config_hash},
                         {"version", m.version}};
  return j.dump(2) + "\n";
}

SweepMeta read_sweep_meta(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  std::ifstream in(path);
  if (!in)
    throw Error(located(path, 0, "cannot open the sweep description (is this a sweep directory?)"));
  try {
    const auto j = nlohmann::json::parse(in);
    return SweepMeta{j.at("experiment").get<std::string>(), j.at("scenario").get<std::string>(),
                     j.at("config_hash").get<std::string>(), j.value("version", "")};
  } catch (const nlohmann::json::exception& e) {
    throw Error(located(path, 0, std::string("bad sweep description: ") + e.what()));
  }
}

SweepSummary read_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(located(path, 0, "cannot open the summary file"));
  try {
    const auto j = nlohmann::json::parse(in);
    SweepSummary s;
    s.experiment = j.value("experiment", "");
    s.config_hash = j.value("config_hash", "");
    for (const auto& h : j.at("heights")) {
      HeightSummary hs;
      hs.height_m = h.at("height_m").get<double>();
      hs.trials = h.at("trials").get<int>();
      hs.successes = h.at("successes").get<int>();
      hs.rate = h.at("rate").get<double>();
      hs.wilson_lo = h.at("wilson95").at(0).get<double>();
      hs.wilson_hi = h.at("wilson95").at(1).get<double>();
      hs.outcomes = h.at("outcomes").get<std::map<std::string, int>>();
      hs.paper_rate = h.value("paper_rate", 1.0);
      s.heights.push_back(hs);
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(located(path, 0, std::string("bad summary: ") + e.what()));
  }
}

}  // namespace amosclimb
