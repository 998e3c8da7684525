// libfuzzer target: a scenario that passes its checks runs a few mujoco steps without a crash
// (a build without mujoco refuses every input with a setup error)
#include "fuzz_trial.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  amosclimb::fuzz::run_scenario_steps(data, size, "mujoco");
  return 0;
}
