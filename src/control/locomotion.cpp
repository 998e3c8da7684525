#include "amosclimb/control/locomotion.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {

LocomotionConfig gait_defaults(Gait gait) {
  LocomotionConfig c;
  c.gait = gait;
  switch (gait) {
    case Gait::kWave:  // 1/6 of the cycle in swing, legs 0.8 s apart
      c.cpg = CpgConfig{0.03, 0.85};
      c.delay_steps = 16;
      break;
    case Gait::kTetrapod:  // a third in swing, diagonal pairs {R3 L2} {R2 L1} {R1 L3}
      c.cpg = CpgConfig{0.14, 0.7};  // 27 % of the cycle above 0.7
      c.delay_steps = 12;  // a third of the 36-step period
      c.delay_slots = {0, 1, 2, 2, 3, 4};
      break;
    case Gait::kTripod:  // half in swing, legs half a period apart
      c.cpg = CpgConfig{0.18, 0.0};
      c.delay_steps = 15;
      break;
  }
  return c;
}

const char* to_string(Gait g) {
  return g == Gait::kWave ? "wave" : g == Gait::kTetrapod ? "tetrapod" : "tripod";
}

int Locomotion::delay_order(int leg) {
  // right hind, right middle, right front, left hind, left middle, left front
  static constexpr int order[kLegs] = {2, 1, 0, 5, 4, 3};  // indexed by Leg
  return order[leg];
}

Locomotion::Locomotion(const LocomotionConfig& c)
    : config_(c),
      cpg_(c.cpg.mi),
      pp_(cpg_, c.cpg.pp_threshold),
      psn_(c.cpg.pp_threshold),
      delay_(*std::max_element(c.delay_slots.begin(), c.delay_slots.end()) * c.delay_steps + 1,
             {0, 0, -1, -1, 0}) {
  // start at the requested phase by free-running the oscillator
  const int skip =
      static_cast<int>(std::lround(c.initial_phase / (2 * M_PI) * cpg_.period_steps()));
  for (int i = 0; i < skip + 200; ++i) step();
}

const std::array<LegPattern, kLegs>& Locomotion::step() {
  cpg_.step();
  const double c0 = cpg_.output(0), c1 = cpg_.output(1);
  pp_.step(c0);
  psn_out_ = psn_.step(c0, c1, config_.phase_switch);
  vrn_left_.step(pp_.output(), config_.steer_left);
  vrn_right_.step(pp_.output(), config_.steer_right);
  delay_.push({vrn_left_.output(), vrn_right_.output(), psn_out_.ctr, psn_out_.fti,
               pp_.rising() ? 1.0 : 0.0});
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto& s = delay_.tap(delay_of(leg));
    const bool left = leg >= kL1;
    // the vrn approximates x*y with a gain of about 0.86 at the corners: rescale to +-1
    legs_[leg] = LegPattern{(left ? s[0] : s[1]) / 0.86, s[2], s[3], s[4] > 0.5};
  }
  return legs_;
}

}  // namespace amosclimb
