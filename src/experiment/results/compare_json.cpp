#include <cstdlib>
#include <nlohmann/json.hpp>

#include "amosclimb/experiment/compare.hpp"

namespace amosclimb {
namespace {

// a value as json: numbers and booleans as such, anything else as text
nlohmann::json typed_value(const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (!v.empty() && *end == '\0' && canonical_value(v) == number_text(d)) return d;
  if (v == "true" || v == "false") return v == "true";
  return v;
}

nlohmann::json values_object(const Values& values) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : values) j[k] = typed_value(v);
  return j;
}

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string comparison_json(const Comparison& c) {
  nlohmann::json j;
  j["a"] = c.a_name;
  j["b"] = c.b_name;
  if (!c.by.empty()) j["by"] = c.by;
  j["differences"] = c.differences;
  j["cells"] = nlohmann::json::array();
  for (const auto& r : c.rows) {
    nlohmann::json row{{"values", values_object(r.values)},
                       {"a", {{"successes", r.a_successes}, {"trials", r.a_trials}}},
                       {"b", {{"successes", r.b_successes}, {"trials", r.b_trials}}},
                       {"difference", r.difference},
                       {"newcombe95", {r.interval.lo, r.interval.hi}},
                       {"fisher_p", r.p},
                       {"time_to_climb_median_s",
                        {{"a", optional_number(r.a_ttc_median)},
                         {"b", optional_number(r.b_ttc_median)}}},
                       {"mann_whitney_p", optional_number(r.ttc_p)}};
    if (!r.label.empty()) row["levels"] = r.label;
    j["cells"].push_back(row);
  }
  j["only_a"] = nlohmann::json::array();
  for (const auto& v : c.only_a) j["only_a"].push_back(values_object(v));
  j["only_b"] = nlohmann::json::array();
  for (const auto& v : c.only_b) j["only_b"].push_back(values_object(v));
  j["warnings"] = c.warnings;
  return j.dump(2) + "\n";
}

}  // namespace amosclimb
