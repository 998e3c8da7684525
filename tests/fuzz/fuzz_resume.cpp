// libfuzzer target: the resume planner on a sweep directory of mutated records. the input is
// split at lines "--" into the records of a small experiment's planned trials; each is checked,
// moved aside when refused, and the summary's completeness test runs on what stands.
#include <filesystem>
#include <fstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "fuzz_common.hpp"

namespace {

namespace fs = std::filesystem;

const amosclimb::Experiment& experiment() {
  static const amosclimb::Experiment e = [] {
    const std::string path = "/tmp/amosclimb_fuzz_resume_" + std::to_string(::getpid()) + ".yaml";
    std::ofstream(path) << "name: fuzz\nscenario: " AMOSCLIMB_SOURCE_DIR
                           "/scenarios/step_13cm.yaml\nheights: [0.09, 0.13]\ntrials: 2\n";
    return amosclimb::load_experiment(path);
  }();
  return e;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto specs = amosclimb::expand_trials(experiment());
  const std::string dir = "/tmp/amosclimb_fuzz_resume_" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir + "/trials");
  const std::string text = amosclimb::fuzz::text(data, size);
  size_t from = 0;
  for (const auto& spec : specs) {
    const size_t at = text.find("\n--\n", from);
    const std::string part =
        text.substr(from, at == std::string::npos ? std::string::npos : at - from);
    std::ofstream(dir + "/trials/" + spec.id() + ".json", std::ios::binary) << part;
    if (at == std::string::npos) break;
    from = at + 4;
  }
  try {
    for (const auto& spec : specs) {
      if (!fs::exists(dir + "/trials/" + spec.id() + ".json")) continue;
      amosclimb::TrialRecord r;
      const std::string why = amosclimb::check_record(dir, spec, "", &r);
      if (!why.empty()) amosclimb::reject_record(dir, spec.id(), why);
    }
    amosclimb::planned_records({dir}, specs, "");
  } catch (const amosclimb::Error&) {
  }
  return 0;
}
