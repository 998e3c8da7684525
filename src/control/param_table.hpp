// a controller module's parameters as one table: each row declares a parameter (name, default,
// range, unit, meaning: what `controller.params.*` shows) beside the config member it sets, so
// the declaration and the reader cannot drift apart
#pragma once

#include <string>
#include <vector>

#include "amosclimb/core/error.hpp"
#include "amosclimb/sdk/controller.hpp"

namespace amosclimb {

template <class Config>
struct ParamRow {
  sdk::ParamSpec spec;
  double Config::*number = nullptr;  // the member the value sets, or
  bool Config::*flag = nullptr;      // a switch, on above 0.5
};

template <class Config>
std::vector<sdk::ParamSpec> param_specs(const std::vector<ParamRow<Config>>& rows) {
  std::vector<sdk::ParamSpec> specs;
  for (const ParamRow<Config>& r : rows) specs.push_back(r.spec);
  return specs;
}

// values in the rows' order; `what` names the module in the error
template <class Config>
Config read_params(const std::vector<ParamRow<Config>>& rows, const std::vector<double>& values,
                   const std::string& what) {
  if (values.size() != rows.size())
    throw Error(what + ": expected " + std::to_string(rows.size()) + " parameters, got " +
                std::to_string(values.size()));
  Config c;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].number) c.*rows[i].number = values[i];
    if (rows[i].flag) c.*rows[i].flag = values[i] > 0.5;
  }
  return c;
}

}  // namespace amosclimb
