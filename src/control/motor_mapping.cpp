#include "amosclimb/control/motor_mapping.hpp"

#include <cmath>

namespace amosclimb {
namespace {

double to_rad(const JointMap& m, double signal) {
  return (m.mid + m.half * signal) * M_PI / 180.0;
}

const JointMap& tc_map(int leg, const MotorMappingConfig& c) {
  const int pos = leg % 3;  // 0 front, 1 middle, 2 hind
  return pos == 0 ? c.tc_front : pos == 1 ? c.tc_middle : c.tc_hind;
}

}  // namespace

MotorCommand map_motors(const PreMotor& s, const MotorMappingConfig& c) {
  MotorCommand cmd;
  for (int leg = 0; leg < kLegs; ++leg) {
    cmd.target[joint_id(leg, kTC)] = to_rad(tc_map(leg, c), s.tc[leg]);
    cmd.target[joint_id(leg, kCTr)] = to_rad(c.ctr, s.ctr[leg]);
    cmd.target[joint_id(leg, kFTi)] = to_rad(c.fti, s.fti[leg]);
  }
  cmd.target[kBackbone] = to_rad(c.bj, s.bj);
  return cmd;
}

}  // namespace amosclimb
