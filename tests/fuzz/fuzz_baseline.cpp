// libfuzzer target: the baseline reader of `amosclimb check`
#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    amosclimb::load_baseline(amosclimb::fuzz::as_file(data, size, ".yaml"));
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
