#include "amosclimb/world/config.hpp"

namespace amosclimb {

const char* to_string(StepMethod m) {
  return m == StepMethod::kQuickStep ? "quickstep" : "worldstep";
}

const char* to_string(Engine e) {
  return e == Engine::kMujoco ? "mujoco" : "ode";
}

const char* to_string(ServoModel m) {
  return m == ServoModel::kIdeal ? "ideal" : "torque_speed";
}

const char* to_string(FrictionCone c) {
  return c == FrictionCone::kElliptic ? "elliptic" : "pyramidal";
}

const char* to_string(SpringMass s) {
  switch (s) {
    case SpringMass::kBody:
      return "body";
    case SpringMass::kBodyShells:
      return "body_shells";
    case SpringMass::kFootShare:
      break;
  }
  return "foot_share";
}

const char* to_string(FrictionSolve f) {
  return f == FrictionSolve::kLcp ? "lcp" : "coulomb";
}

}  // namespace amosclimb
