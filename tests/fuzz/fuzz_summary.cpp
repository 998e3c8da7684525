// libfuzzer target: a summary as compare, check and --fail-if-worse read it, then their
// statistics on it (every loop bounded by the checked counts)
#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/compare.hpp"
#include "amosclimb/experiment/results.hpp"
#include "amosclimb/experiment/stats.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto s = amosclimb::summary_from_text(amosclimb::fuzz::text(data, size), "fuzz.json");
    amosclimb::check_summary(s, "fuzz.json");
    const auto c = amosclimb::compare_summaries(s, s);
    amosclimb::comparison_table(c, "a", "b");
    amosclimb::comparison_json(c);
    for (const auto& cell : s.cells) amosclimb::binomial_cdf(cell.successes, cell.trials, 0.9);
    amosclimb::summary_table(s);
    amosclimb::summary_csv(s);
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
