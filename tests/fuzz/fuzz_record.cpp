// libfuzzer target: a trial record's json, as a tampered sweep directory would hold it
#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/results.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto r =
        amosclimb::record_from_json(amosclimb::fuzz::text(data, size), "fuzz.json", false);
    amosclimb::summarize({r}, "fuzz", "0");
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
