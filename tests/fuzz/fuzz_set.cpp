// libfuzzer target: --set overrides (one per line) on the shipped 13 cm scenario
#include <sstream>
#include <vector>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/scenario.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets;
  std::stringstream lines(amosclimb::fuzz::text(data, size));
  for (std::string line; std::getline(lines, line);) sets.push_back(line);
  try {
    amosclimb::load_scenario(AMOSCLIMB_SOURCE_DIR "/scenarios/step_13cm.yaml", sets);
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
