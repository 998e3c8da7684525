#pragma once
#include <deque>
// leg reflex control (paper Fig. 4), one module per leg: the searching reflex with its forward
// model, and the elevator reflex on the infrared sensor (swing only).
namespace amosclimb {

struct SearchingConfig {
  bool enabled = true;
  double error_threshold = 0.15;  // Delta >= this accumulates (paper)
  double gain = 0.04;             // CTr signal shift per unit of Delta* (down)
  int forward_delay = 5;          // forward model latency: command to expected touch-down [steps]
  double fti_ratio = 1.0;         // FTi shift per CTr shift (keeps the tibia near vertical)
  double max_shift = 2.5;         // largest CTr signal shift
  double front_scale = 0.5;       // front legs share (halved, as in the public code)
};

struct ElevatorConfig {
  bool enabled = true;
  double ir_lowpass = 0.5;  // ir preprocessing: recurrent low-pass weight [-]
  double ir_floor = 0.05;   // ir preprocessing: noise floor removed after the low-pass [-]
  double threshold = 0.01;  // ir threshold neuron (paper)
  double gain = 40.0;       // threshold neuron slope onto sigma_e
  double ctr_shift = 1.5;   // CTr signal shift at full sigma_e (up)
  double fti_shift = 8.0;   // FTi signal shift at full sigma_e (up)
  double hold = 1.0;        // sigma_e self-connection: the lift lasts the rest of the swing
};

struct LegReflexInputs {
  double ctr_command = -1.0;   // the cpg's CTr signal for this leg (efference copy)
  double fc = 1.0;             // +1 no contact, -1 contact
  double ir = 0.0;             // 0..1
  bool swing = false;          // the leg is in its swing phase
  bool swing_started = false;  // first step of a swing
};

struct LegShift {
  double ctr = 0.0;  // signal shifts added to the pre-motor neurons
  double fti = 0.0;
};

class LegReflexes {
 public:
  LegReflexes(const SearchingConfig& s, const ElevatorConfig& e, bool front)
      : search_(s), elevator_(e), front_(front) {}
  LegShift step(const LegReflexInputs& in);

  double forward_model() const { return forward_; }  // expected fc
  double delta() const { return delta_; }
  double delta_star() const { return delta_star_; }
  double sigma_e() const { return sigma_e_; }
  double ir_preprocessed() const { return ir_pre_; }

 private:
  SearchingConfig search_;
  ElevatorConfig elevator_;
  bool front_;
  std::deque<double> efference_;  // the forward model's delay chain
  double forward_ = -1.0;
  double delta_ = 0.0;
  double delta_star_ = 0.0;
  double sigma_e_ = 0.0;
  double ir_lowpassed_ = 0.0;
  double ir_pre_ = 0.0;
};

}  // namespace amosclimb
