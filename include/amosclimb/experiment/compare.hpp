#pragma once
// two runs compared cell by cell: both rates, the difference with newcombe's 95 % interval and
// the two-sided p of fisher's exact test.
#include <string>
#include <vector>

#include "amosclimb/experiment/results.hpp"
#include "amosclimb/experiment/stats.hpp"

namespace amosclimb {

struct ComparisonRow {
  Values values;
  int a_successes = 0, a_trials = 0;
  int b_successes = 0, b_trials = 0;
  double difference = 0.0;  // rate b - rate a
  Interval interval;        // of the difference, 95 %
  double p = 1.0;           // fisher, two-sided
  // b is significantly worse than a at this level
  bool b_worse(double level) const { return p < level && difference < 0; }
};

struct Comparison {
  std::string a_name, b_name;
  std::vector<std::string> keys;
  std::vector<ComparisonRow> rows;
  std::vector<Values> only_a, only_b;  // cells present in one run only
};

Comparison compare_summaries(const SweepSummary& a, const SweepSummary& b);
std::string comparison_table(const Comparison& c, const std::string& a_label,
                             const std::string& b_label);
std::string comparison_json(const Comparison& c);  // json/compare_json.cpp

}  // namespace amosclimb
