// per-height success rates with wilson intervals, from trial records only.
#include <cstdio>
#include <sstream>

#include "amosclimb/experiment/stats.hpp"
#include "amosclimb/experiment/sweep.hpp"

namespace amosclimb {

SweepSummary summarize(const std::vector<TrialRecord>& records, const std::string& experiment,
                       const std::string& hash) {
  SweepSummary s;
  s.experiment = experiment;
  s.config_hash = hash;
  std::map<long, HeightSummary> by_height;  // keyed by micrometres
  for (const auto& r : records) {
    HeightSummary& h = by_height[std::lround(r.height_m * 1e6)];
    h.height_m = r.height_m;
    ++h.trials;
    if (r.outcome == Outcome::kClimbed) ++h.successes;
    ++h.outcomes[to_string(r.outcome)];
  }
  for (auto& kv : by_height) {
    HeightSummary h = kv.second;
    h.rate = h.trials ? static_cast<double>(h.successes) / h.trials : 0.0;
    const Interval w = wilson_interval(h.successes, h.trials);
    h.wilson_lo = w.lo;
    h.wilson_hi = w.hi;
    h.paper_rate = 1.0;  // paper section v: 20/20 at every height 9..13 cm
    s.heights.push_back(h);
  }
  return s;
}

namespace {

std::string outcome_list(const HeightSummary& h) {
  std::string o;
  for (const auto& kv : h.outcomes)
    o += (o.empty() ? "" : " ") + kv.first + "=" + std::to_string(kv.second);
  return o;
}

std::string summary_csv(const SweepSummary& s) {
  std::ostringstream o;
  o << "height_m,trials,successes,rate,wilson95_lo,wilson95_hi,paper_rate,climbed,stuck,fell,"
       "timeout,"
       "numerical_failure\n";
  for (const auto& h : s.heights) {
    auto count = [&](const char* k) {
      const auto it = h.outcomes.find(k);
      return it == h.outcomes.end() ? 0 : it->second;
    };
    char line[256];
    std::snprintf(line, sizeof line, "%.3f,%d,%d,%.4f,%.4f,%.4f,%.2f,%d,%d,%d,%d,%d\n", h.height_m,
                  h.trials, h.successes, h.rate, h.wilson_lo, h.wilson_hi, h.paper_rate,
                  count("climbed"), count("stuck"), count("fell"), count("timeout"),
                  count("numerical_failure"));
    o << line;
  }
  return o.str();
}

}  // namespace

void write_summary(const SweepSummary& s, const std::string& dir) {
  write_atomically(dir + "/summary.csv", summary_csv(s));
  write_atomically(dir + "/summary.json", summary_to_json(s));
}

std::string summary_table(const SweepSummary& s) {
  std::ostringstream o;
  o << "height   climbed  rate    wilson 95 %      paper  outcomes\n";
  for (const auto& h : s.heights) {
    char line[256];
    std::snprintf(line, sizeof line, "%4.0f cm  %2d/%-2d   %5.1f %%  [%5.1f, %5.1f] %%  %3.0f %%  ",
                  h.height_m * 100, h.successes, h.trials, 100 * h.rate, 100 * h.wilson_lo,
                  100 * h.wilson_hi, 100 * h.paper_rate);
    o << line << outcome_list(h) << "\n";
  }
  return o.str();
}

}  // namespace amosclimb
