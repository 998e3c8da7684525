#pragma once
// the end of a sweep, merge or limit run: summary files, the table and the plot.
#include <string>
#include <vector>

#include "amosclimb/experiment/experiment.hpp"
#include "amosclimb/experiment/results.hpp"

namespace amosclimb::cli {

// summarises the records of dirs into out (summary.json, summary.csv, trials.csv), prints the
// table (unless quiet) and draws the success-rate plot
// (limit: cells sorted by height rather than in sampling order). planned: every one of these
// trials must have a valid record of config hash planned_hash (else nothing is written); null:
// whatever dirs hold
SweepSummary finish_summary(const std::vector<std::string>& dirs, const std::string& out,
                            const Experiment& e, bool quiet = false, bool by_height = false,
                            const std::vector<TrialSpec>* planned = nullptr,
                            const std::string& planned_hash = "");
// runs a plot script of the installed scripts; prints its own error when it fails, and the
// product's path unless quiet
void run_plot(const std::string& script, const std::vector<std::string>& args,
              const std::string& product, bool quiet = false);

}  // namespace amosclimb::cli
