#include "amosclimb/world/config.hpp"

namespace amosclimb {

const char* to_string(StepMethod m) {
  return m == StepMethod::kQuickStep ? "quickstep" : "worldstep";
}

}  // namespace amosclimb
