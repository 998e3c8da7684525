#include "amosclimb/experiment/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "amosclimb/experiment/stats.hpp"

namespace amosclimb {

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
    ComparisonRow r;
    r.values = ca.values;
    r.a_successes = ca.successes;
    r.a_trials = ca.trials;
    r.b_successes = cb->successes;
    r.b_trials = cb->trials;
    r.difference = cb->rate - ca.rate;
    r.interval = newcombe_difference(ca.successes, ca.trials, cb->successes, cb->trials);
    r.p = fisher_exact_two_sided(ca.successes, ca.trials, cb->successes, cb->trials);
    c.rows.push_back(r);
  }
  for (const auto& cb : b.cells) {
    if (!find_cell(a, cb.values)) c.only_b.push_back(cb.values);
  }
  return c;
}

std::string comparison_table(const Comparison& c, const std::string& a_label,
                             const std::string& b_label) {
  std::ostringstream o;
  o << "A: " << a_label << " (" << c.a_name << ")\nB: " << b_label << " (" << c.b_name << ")\n";
  size_t width = 4;
  for (const auto& r : c.rows) width = std::max(width, cell_text(r.values).size());
  char line[256];
  std::snprintf(line, sizeof line, "%-*s  %-9s %-9s %-30s %s\n", static_cast<int>(width), "cell",
                "A", "B", "B - A [newcombe 95 %]", "fisher p");
  o << line;
  for (const auto& r : c.rows) {
    const std::string a = std::to_string(r.a_successes) + "/" + std::to_string(r.a_trials);
    const std::string b = std::to_string(r.b_successes) + "/" + std::to_string(r.b_trials);
    char diff[64];
    std::snprintf(diff, sizeof diff, "%+6.1f %% [%+6.1f, %+6.1f] %%", 100 * r.difference,
                  100 * r.interval.lo, 100 * r.interval.hi);
    std::snprintf(line, sizeof line, "%-*s  %-9s %-9s %-30s %.4f\n", static_cast<int>(width),
                  cell_text(r.values).c_str(), a.c_str(), b.c_str(), diff, r.p);
    o << line;
  }
  for (const auto& v : c.only_a) o << "only in A: " << cell_text(v) << "\n";
  for (const auto& v : c.only_b) o << "only in B: " << cell_text(v) << "\n";
  return o.str();
}

}  // namespace amosclimb
