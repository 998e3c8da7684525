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

bool outcome_from_string(const std::string& name, Outcome& out) {
  for (Outcome o :
       {Outcome::kCompleted, Outcome::kClimbed, Outcome::kStuck, Outcome::kFell, Outcome::kTimeout,
        Outcome::kNumericalFailure, Outcome::kError, Outcome::kReached}) {
    if (name == to_string(o)) {
      out = o;
      return true;
    }
  }
  return false;
}

}  // namespace amosclimb
