#include "amosclimb/experiment/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/stats.hpp"

namespace amosclimb {
namespace {

ComparisonRow make_row(const Values& values, const CellSummary& a, const CellSummary& b) {
  ComparisonRow r;
  r.values = values;
  r.a_successes = a.successes;
  r.a_trials = a.trials;
  r.b_successes = b.successes;
  r.b_trials = b.trials;
  r.difference = b.rate - a.rate;
  r.interval = newcombe_difference(a.successes, a.trials, b.successes, b.trials);
  r.p = fisher_exact_two_sided(a.successes, a.trials, b.successes, b.trials);
  if (a.time_to_climb_s) r.a_ttc_median = a.time_to_climb_s->median;
  if (b.time_to_climb_s) r.b_ttc_median = b.time_to_climb_s->median;
  return r;
}

Values without(const Values& values, const std::string& key) {
  Values rest;
  for (const auto& kv : values) {
    if (kv.first != key) rest.push_back(kv);
  }
  return rest;
}

const std::string* value_of(const Values& values, const std::string& key) {
  for (const auto& kv : values) {
    if (kv.first == key) return &kv.second;
  }
  return nullptr;
}

// the climbing times of the records in a cell
std::vector<double> times_in(const std::vector<TrialRecord>& records, const Values& cell) {
  std::vector<double> t;
  for (const auto& r : records) {
    if (is_success(r.result.outcome) && same_values(r.cell, cell))
      t.push_back(r.result.time_to_climb_s);
  }
  return t;
}

double median_of(std::vector<double> v) { return quartiles(std::move(v)).median; }

std::string p_text(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

}  // namespace

Comparison compare_summaries(const SweepSummary& a, const SweepSummary& b) {
  Comparison c;
  c.a_name = a.experiment;
  c.b_name = b.experiment;
  c.keys = a.keys;
  for (const auto& ca : a.cells) {
    const CellSummary* cb = find_cell(b, ca.values);
    if (!cb) {
      c.only_a.push_back(ca.values);
      continue;
    }
    c.rows.push_back(make_row(ca.values, ca, *cb));
  }
  for (const auto& cb : b.cells) {
    if (!find_cell(a, cb.values)) c.only_b.push_back(cb.values);
  }
  return c;
}

Comparison compare_levels(const SweepSummary& s, const std::string& key) {
  if (std::find(s.keys.begin(), s.keys.end(), key) == s.keys.end()) {
    std::string keys;
    for (const auto& k : s.keys) keys += (keys.empty() ? "" : ", ") + k;
    throw Error("--by " + key + ": error: the sweep does not vary '" + key + "' (it varies " +
                (keys.empty() ? "nothing" : keys) + ")");
  }
  Comparison c;
  c.a_name = c.b_name = s.experiment;
  c.by = key;
  for (const auto& k : s.keys) {
    if (k != key) c.keys.push_back(k);
  }
  // the first level met is the reference; every other level is held against it
  const std::string* first = value_of(s.cells.front().values, key);
  for (const auto& cb : s.cells) {
    const std::string* level = value_of(cb.values, key);
    if (!level || *level == *first) continue;
    const Values rest = without(cb.values, key);
    for (const auto& ca : s.cells) {
      const std::string* ref = value_of(ca.values, key);
      if (!ref || *ref != *first || !same_values(without(ca.values, key), rest)) continue;
      ComparisonRow r = make_row(cb.values, ca, cb);
      r.label = *first + " vs " + *level;
      c.rows.push_back(r);
    }
  }
  if (c.rows.empty())
    throw Error("--by " + key + ": error: the sweep has only one level of '" + key + "'");
  return c;
}

void add_times(Comparison& c, const std::vector<TrialRecord>& a,
               const std::vector<TrialRecord>& b) {
  for (auto& r : c.rows) {
    // compare --by: the reference level's cell is the row's cell with the first level
    Values a_cell = r.values;
    if (!c.by.empty()) {
      for (auto& kv : a_cell) {
        if (kv.first == c.by) kv.second = r.label.substr(0, r.label.find(" vs "));
      }
    }
    const auto ta = times_in(a, a_cell), tb = times_in(b, r.values);
    r.a_ttc_median = ta.empty() ? std::nullopt : std::optional<double>(median_of(ta));
    r.b_ttc_median = tb.empty() ? std::nullopt : std::optional<double>(median_of(tb));
    r.ttc_p = ta.empty() || tb.empty() ? std::nullopt : std::optional<double>(mann_whitney_p(ta, tb));
  }
}

void add_sample_size_warnings(Comparison& c, double level) {
  std::map<std::pair<int, int>, double> rate, times;
  for (const auto& r : c.rows) {
    const double p = fisher_smallest_p(r.a_trials, r.b_trials);
    if (p >= level) rate[{r.a_trials, r.b_trials}] = p;
    if (r.ttc_p) {
      const int na = r.a_successes, nb = r.b_successes;
      const double q = mann_whitney_smallest_p(na, nb);
      if (q >= level) times[{na, nb}] = q;
    }
  }
  const std::string at = " can reach p < " + p_text(level).substr(0, 4);
  for (const auto& [n, p] : rate) {
    c.warnings.push_back("warning: with n = " + std::to_string(n.first) + " and " +
                         std::to_string(n.second) + " trials no difference in rate" + at +
                         " (the smallest possible p is " + p_text(p) + "); run more trials");
  }
  for (const auto& [n, p] : times) {
    c.warnings.push_back("warning: with " + std::to_string(n.first) + " and " +
                         std::to_string(n.second) + " climbs no difference in time to climb" +
                         at + " (the smallest possible p is " + p_text(p) + ")");
  }
}

std::vector<std::string> value_differences(const Values& a, const Values& b) {
  std::vector<std::string> out;
  for (const auto& [k, v] : a) {
    const std::string* w = value_of(b, k);
    if (!w) {
      out.push_back(k + ": " + v + " -> (not set)");
    } else if (canonical_value(*w) != canonical_value(v)) {
      out.push_back(k + ": " + v + " -> " + *w);
    }
  }
  for (const auto& [k, w] : b) {
    if (!value_of(a, k)) out.push_back(k + ": (not set) -> " + w);
  }
  return out;
}

std::string comparison_table(const Comparison& c, const std::string& a_label,
                             const std::string& b_label) {
  std::ostringstream o;
  if (c.by.empty()) {
    o << "A: " << a_label << " (" << c.a_name << ")\nB: " << b_label << " (" << c.b_name << ")\n";
    if (c.differences.empty()) o << "A and B differ in no key\n";
    for (const auto& d : c.differences) o << "differs: " << d << "\n";
  } else {
    o << a_label << " (" << c.a_name << "): the levels of " << c.by
      << ", A the first level, B each other\n";
  }
  const auto cell_of = [&c](const ComparisonRow& r) {
    const std::string rest = cell_text(c.by.empty() ? r.values : without(r.values, c.by));
    if (c.by.empty()) return rest;
    return (rest.empty() ? "" : rest + ", ") + c.by + " " + r.label;
  };
  size_t width = 4;
  for (const auto& r : c.rows) width = std::max(width, cell_of(r).size());
  char line[320];
  std::snprintf(line, sizeof line, "%-*s  %-9s %-9s %-30s %-9s %-9s %-9s %-9s %s\n",
                static_cast<int>(width), "cell", "A", "B", "B - A [newcombe 95 %]", "fisher p",
                "ttc A", "ttc B", "B - A", "rank p");
  o << line;
  const auto seconds = [](const std::optional<double>& t) {
    char b[32];
    if (t) {
      std::snprintf(b, sizeof b, "%.1f s", *t);
    } else {
      std::snprintf(b, sizeof b, "-");
    }
    return std::string(b);
  };
  for (const auto& r : c.rows) {
    const std::string a = std::to_string(r.a_successes) + "/" + std::to_string(r.a_trials);
    const std::string b = std::to_string(r.b_successes) + "/" + std::to_string(r.b_trials);
    char diff[64], dt[32], rank[32];
    std::snprintf(diff, sizeof diff, "%+6.1f %% [%+6.1f, %+6.1f] %%", 100 * r.difference,
                  100 * r.interval.lo, 100 * r.interval.hi);
    if (r.a_ttc_median && r.b_ttc_median) {
      std::snprintf(dt, sizeof dt, "%+.1f s", *r.b_ttc_median - *r.a_ttc_median);
    } else {
      std::snprintf(dt, sizeof dt, "-");
    }
    if (r.ttc_p) {
      std::snprintf(rank, sizeof rank, "%.4f", *r.ttc_p);
    } else {
      std::snprintf(rank, sizeof rank, "-");
    }
    std::snprintf(line, sizeof line, "%-*s  %-9s %-9s %-30s %-9.4f %-9s %-9s %-9s %s\n",
                  static_cast<int>(width), cell_of(r).c_str(), a.c_str(), b.c_str(), diff, r.p,
                  seconds(r.a_ttc_median).c_str(), seconds(r.b_ttc_median).c_str(), dt, rank);
    o << line;
  }
  for (const auto& v : c.only_a) o << "only in A: " << cell_text(v) << "\n";
  for (const auto& v : c.only_b) o << "only in B: " << cell_text(v) << "\n";
  for (const auto& w : c.warnings) o << w << "\n";
  return o.str();
}

}  // namespace amosclimb
