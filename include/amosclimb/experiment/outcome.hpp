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

// every outcome, in the order summaries list them
inline constexpr Outcome kAllOutcomes[] = {
    Outcome::kCompleted, Outcome::kClimbed,          Outcome::kStuck, Outcome::kFell,
    Outcome::kTimeout,   Outcome::kNumericalFailure, Outcome::kError, Outcome::kReached};

const char* to_string(Outcome o);
// one line on what the outcome means (the generated reference)
const char* outcome_meaning(Outcome o);
// climbed and reached count as successes
bool is_success(Outcome o);
// the outcome reference as a markdown table
std::string outcome_reference_markdown();
// the inverse; returns false for an unknown name
bool outcome_from_string(const std::string& name, Outcome& out);

}  // namespace amosclimb
