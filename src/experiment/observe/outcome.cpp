#include "amosclimb/experiment/outcome.hpp"

namespace amosclimb {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kClimbed:
      return "climbed";
    case Outcome::kStuck:
      return "stuck";
    case Outcome::kFell:
      return "fell";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kNumericalFailure:
      return "numerical_failure";
    case Outcome::kError:
      return "error";
    case Outcome::kReached:
      return "reached";
  }
  return "?";
}

const char* outcome_meaning(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "a scenario without a step or goal ran its duration (standing, walking)";
    case Outcome::kClimbed:
      return "up on the step's top: trunk over it, all six feet on it, the feet carrying the "
             "weight, held for outcome.settle_s";
    case Outcome::kStuck:
      return "the trunk advanced less than outcome.stuck_progress_m in outcome.stuck_window_s";
    case Outcome::kFell:
      return "the rear segment's roll or pitch passed outcome.flip_deg, or the trunk fell off "
             "the step";
    case Outcome::kTimeout:
      return "the duration ran out while still progressing";
    case Outcome::kNumericalFailure:
      return "a body state became non-finite or ran away, or the engine gave up";
    case Outcome::kError:
      return "the trial could not run (a setup or i/o error, a crashed worker); not physics";
    case Outcome::kReached:
      return "beyond outcome.goal.x_min with the climbed posture, weight and hold (terrain)";
  }
  return "?";
}

bool is_success(Outcome o) { return o == Outcome::kClimbed || o == Outcome::kReached; }

std::string outcome_reference_markdown() {
  std::string t = "| outcome | success | meaning |\n|---|---|---|\n";
  for (Outcome o : kAllOutcomes) {
    t += std::string("| `") + to_string(o) + "` | " + (is_success(o) ? "yes" : "no") + " | " +
         outcome_meaning(o) + " |\n";
  }
  return t;
}

bool outcome_from_string(const std::string& name, Outcome& out) {
  for (Outcome o : kAllOutcomes) {
    if (name == to_string(o)) {
      out = o;
      return true;
    }
  }
  return false;
}

}  // namespace amosclimb
