#pragma once
// a trial's trace kept in memory, as columns: one row per control step (tests only).
#include <stdexcept>
#include <string>
#include <vector>

#include "amosclimb/experiment/trial.hpp"

namespace amosclimb::test {

struct RecordedTrace {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  TrialResult result;

  int col(const std::string& n) const;
  double at(size_t row, const std::string& n) const { return rows[row][col(n)]; }
  // the time of the first row from `from` on where f(row) holds, or -1
  template <class F>
  double first(F f, size_t from = 0) const {
    for (size_t i = from; i < rows.size(); ++i) {
      if (f(i)) return at(i, "time");
    }
    return -1;
  }
  // the first row at or after time t
  size_t row_at(double t) const;
};

RecordedTrace record_trial(const RobotModel& model, const Scenario& s, std::uint64_t seed);

}  // namespace amosclimb::test
