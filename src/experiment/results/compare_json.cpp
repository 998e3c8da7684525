#include <nlohmann/json.hpp>

#include "amosclimb/experiment/compare.hpp"

namespace amosclimb {
namespace {

nlohmann::json values_object(const Values& values) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : values) j[k] = v;
  return j;
}

}  // namespace

std::string comparison_json(const Comparison& c) {
  nlohmann::json j;
  j["a"] = c.a_name;
  j["b"] = c.b_name;
  j["cells"] = nlohmann::json::array();
  for (const auto& r : c.rows) {
    j["cells"].push_back({{"values", values_object(r.values)},
                          {"a", {{"successes", r.a_successes}, {"trials", r.a_trials}}},
                          {"b", {{"successes", r.b_successes}, {"trials", r.b_trials}}},
                          {"difference", r.difference},
                          {"newcombe95", {r.interval.lo, r.interval.hi}},
                          {"fisher_p", r.p}});
  }
  j["only_a"] = nlohmann::json::array();
  for (const auto& v : c.only_a) j["only_a"].push_back(values_object(v));
  j["only_b"] = nlohmann::json::array();
  for (const auto& v : c.only_b) j["only_b"].push_back(values_object(v));
  return j.dump(2) + "\n";
}

}  // namespace amosclimb
