#include "recorded_trace.hpp"

namespace amosclimb::test {

int RecordedTrace::col(const std::string& n) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == n) return static_cast<int>(i);
  }
  throw std::runtime_error("no trace column " + n);
}

size_t RecordedTrace::row_at(double t) const {
  for (size_t i = 0; i < rows.size(); ++i) {
    if (at(i, "time") >= t) return i;
  }
  return rows.size();
}

RecordedTrace record_trial(const RobotModel& model, const Scenario& s, std::uint64_t seed) {
  RecordedTrace t;
  t.names = trace_columns(s);
  TrialHooks hooks;
  hooks.want_signals = true;
  hooks.on_control = [&](const World&, const std::vector<double>& row) { t.rows.push_back(row); };
  t.result = run_trial(model, s, seed, hooks);
  return t;
}

}  // namespace amosclimb::test
