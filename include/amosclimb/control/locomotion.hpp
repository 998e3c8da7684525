#pragma once
// neural locomotion control: cpg -> post-processing -> psn / vrns -> delay line.
#include <array>
#include <memory>

#include "amosclimb/control/cpg.hpp"
#include "amosclimb/control/delay_line.hpp"
#include "amosclimb/control/psn.hpp"
#include "amosclimb/control/signals.hpp"
#include "amosclimb/control/vrn.hpp"

namespace amosclimb {

enum class Gait { kWave, kTetrapod, kTripod };

struct LocomotionConfig {
  Gait gait = Gait::kWave;
  CpgConfig cpg;         // mi and pp threshold (set from the gait unless given)
  int delay_steps = 16;  // t_d between successive legs [control steps] (0.8 s at 20 Hz)
  // how many t_d each leg lags, in delay-line order R3 R2 R1 L3 L2 L1; a uniform 0..5 is the
  // paper's wave (and, with t_d half a period, the tripod); the tetrapod needs L3 beside R1
  std::array<int, kLegs> delay_slots{0, 1, 2, 3, 4, 5};
  double steer_left = 1.0;  // vrn inputs: +1 forward, -1 backward per side
  double steer_right = 1.0;
  double phase_switch = 0.0;   // psn switch input
  double initial_phase = 0.0;  // cpg phase at start [rad]
};

// the gait's defaults for mi, pp threshold and delay
LocomotionConfig gait_defaults(Gait gait);
const char* to_string(Gait g);

struct LegPattern {
  double tc = 0.0, ctr = -1.0, fti = -1.0;
  bool swing = false;
};

class Locomotion {
 public:
  explicit Locomotion(const LocomotionConfig& c);
  // one control step; returns every leg's pattern
  const std::array<LegPattern, kLegs>& step();

  const So2Cpg& cpg() const { return cpg_; }
  double pp() const { return pp_.output(); }
  const PsnOutput& psn() const { return psn_out_; }
  double vrn_left() const { return vrn_left_.output(); }
  double vrn_right() const { return vrn_right_.output(); }
  const std::array<LegPattern, kLegs>& legs() const { return legs_; }
  // position of a leg in the delay line (R3 first)
  static int delay_order(int leg);
  // the leg's lag behind the right hind leg [control steps]
  int delay_of(int leg) const {
    return config_.delay_slots[delay_order(leg)] * config_.delay_steps;
  }

 private:
  LocomotionConfig config_;
  So2Cpg cpg_;
  PostProcessing pp_;
  Psn psn_;
  Vrn vrn_left_, vrn_right_;
  PsnOutput psn_out_;
  // delayed: left tc, right tc, ctr, fti, swing
  DelayLine<5> delay_;
  std::array<LegPattern, kLegs> legs_{};
};

}  // namespace amosclimb
