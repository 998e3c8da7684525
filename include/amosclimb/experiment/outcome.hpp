#pragma once
// how a trial ended: data, never an exception.
#include <string>

namespace amosclimb {

// kClimbed: up on a step's top; kReached: at a terrain's goal (outcome.goal), both successes.
// kError: the trial could not run (a setup or i/o error, a crashed worker): not physics
enum class Outcome {
  kCompleted,
  kClimbed,
  kStuck,
  kFell,
  kTimeout,
  kNumericalFailure,
  kError,
  kReached
};

const char* to_string(Outcome o);
// the inverse; returns false for an unknown name
bool outcome_from_string(const std::string& name, Outcome& out);

}  // namespace amosclimb
