#include "amosclimb/control/signals.hpp"

namespace amosclimb {

const char* leg_name(int leg) {
  static const char* names[kLegs] = {"R1", "R2", "R3", "L1", "L2", "L3"};
  return names[leg];
}

std::string joint_name(int id) {
  if (id == kBackbone) return "BJ";
  static const char* kinds[3] = {"TC", "CTr", "FTi"};
  return std::string(leg_name(id / 3)) + "_" + kinds[id % 3];
}

}  // namespace amosclimb
