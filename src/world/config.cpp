#include "amosclimb/world/config.hpp"

namespace amosclimb {

const char* to_string(ServoModel m) {
  return m == ServoModel::kIdeal ? "ideal" : "torque_speed";
}

}  // namespace amosclimb
