#pragma once
// two runs compared cell by cell: both rates, the difference with newcombe's 95 % interval and
// the two-sided p of fisher's exact test.
#include <optional>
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
  std::string label;        // compare --by: "LEVEL_A vs LEVEL_B" of the key; "" otherwise
  // median time to climb of the successes [s], and the mann-whitney p of the two sets of
  // times (only where both runs' trial records were read)
  std::optional<double> a_ttc_median, b_ttc_median;
  std::optional<double> ttc_p;
  // b is significantly worse than a at this level
  bool b_worse(double level) const { return p < level && difference < 0; }
};

struct Comparison {
  std::string a_name, b_name;
  std::vector<std::string> keys;
  std::vector<ComparisonRow> rows;
  std::vector<Values> only_a, only_b;  // cells present in one run only
  std::vector<std::string> differences;  // "key: value in A -> value in B"
  std::vector<std::string> warnings;     // n too small to show a difference
  std::string by;                        // compare --by: the key whose levels are contrasted
};

Comparison compare_summaries(const SweepSummary& a, const SweepSummary& b);
// the levels of one varied key within a sweep: each level against the first, the other keys
// held; throws when the sweep does not vary the key
Comparison compare_levels(const SweepSummary& s, const std::string& key);
// adds each row's median time to climb and the mann-whitney p from the trial records (b for
// compare --by: the same records as a)
void add_times(Comparison& c, const std::vector<TrialRecord>& a,
               const std::vector<TrialRecord>& b);
// warns where a row's n cannot reach p < level for its rate or its times
void add_sample_size_warnings(Comparison& c, double level);
// "key: a -> b" for every key whose value differs (or is in one only)
std::vector<std::string> value_differences(const Values& a, const Values& b);
// a yaml document as dotted keys and scalar texts (yaml/flatten_yaml.cpp)
Values flatten_yaml(const std::string& text);
std::string comparison_table(const Comparison& c, const std::string& a_label,
                             const std::string& b_label);
std::string comparison_json(const Comparison& c);  // json/compare_json.cpp

}  // namespace amosclimb
