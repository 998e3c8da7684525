// libfuzzer target: the scenario reader on arbitrary yaml (the urdf path resolves beside it)
#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/scenario.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    amosclimb::parse_scenario(amosclimb::fuzz::text(data, size),
                              AMOSCLIMB_SOURCE_DIR "/scenarios/fuzz.yaml");
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
