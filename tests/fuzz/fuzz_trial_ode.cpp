// libfuzzer target: a scenario that passes its checks runs a few ode steps without a crash
#include "fuzz_trial.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  amosclimb::fuzz::run_scenario_steps(data, size, "ode");
  return 0;
}
