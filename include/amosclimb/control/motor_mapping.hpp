#pragma once
// motor mapping: normalised pre-motor signals (Fig. 5 signs) to joint angle targets [rad].
#include <array>

#include "amosclimb/control/signals.hpp"

namespace amosclimb {

// angle = mid + half * signal, per joint kind [deg]
struct JointMap {
  double mid = 0.0;
  double half = 0.0;
};

struct MotorMappingConfig {
  JointMap tc_front{25.0, 25.0};   // 0 .. 50 deg
  JointMap tc_middle{-5.0, 25.0};  // -30 .. 20 deg
  JointMap tc_hind{-35.0, 25.0};   // -60 .. -10 deg
  JointMap ctr{45.0, 15.0};        // stance 30 .. swing 60 deg (+ up)
  JointMap fti{-110.0, 5.0};       // stance -115 .. swing -105 deg (+ up)
  JointMap bj{0.0, 30.0};          // sigma_bj -1 .. 1 -> -30 .. 30 deg (+ up), joint limit 45
};

struct PreMotor {
  std::array<double, kLegs> tc{}, ctr{}, fti{};
  double bj = 0.0;
};

MotorCommand map_motors(const PreMotor& signals, const MotorMappingConfig& config);

}  // namespace amosclimb
