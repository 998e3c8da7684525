// libfuzzer target: the experiment reader (vary, randomize, limit, reference) on arbitrary yaml
#include <string>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // "$SRC/" in an input is the source tree, so committed inputs name the shipped scenarios
  std::string text = amosclimb::fuzz::text(data, size);
  for (auto at = text.find("$SRC/"); at != std::string::npos; at = text.find("$SRC/", at))
    text.replace(at, 5, AMOSCLIMB_SOURCE_DIR "/");
  try {
    const auto e = amosclimb::load_experiment(amosclimb::fuzz::as_file(
        reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), ".yaml"));
    if (amosclimb::expand_trials(e).size() > 100000) __builtin_trap();  // bounded at load
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
