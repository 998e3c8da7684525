// libfuzzer target: the experiment reader (vary, randomize, limit, reference) on arbitrary yaml
#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto e = amosclimb::load_experiment(amosclimb::fuzz::as_file(data, size, ".yaml"));
    if (amosclimb::expand_trials(e).size() > 100000) __builtin_trap();  // bounded at load
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
