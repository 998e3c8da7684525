#pragma once
// the so(2) central pattern generator and its post-processing unit (neural locomotion control).
#include "amosclimb/control/neural_net.hpp"

namespace amosclimb {

struct CpgConfig {
  double mi = 0.03;            // modulatory input: 0.03 wave, 0.14 tetrapod, 0.18 tripod [-]
  double pp_threshold = 0.85;  // post-processing: the ramp rises while activity >= this [-]
};

// two tanh neurons, w00 = w11 = 1.4, w01 = -w10 = 0.18 + MI
class So2Cpg {
 public:
  explicit So2Cpg(double mi);
  void step();
  double output(int i) const { return net_.output(i); }
  double activity(int i) const { return net_.activity(i); }
  // free-running period measured at construction [control steps]
  double period_steps() const { return period_; }
  // fraction of a period with output(0) >= threshold (measured the same way)
  double fraction_above(double threshold) const;

 private:
  NeuralNet net_;
  double mi_;
  double period_ = 0.0;
};

// turns a cpg channel into a ramp: rises quickly while the activity is above the threshold
// (swing), falls slowly otherwise (stance), spanning -1..1 once per period
class PostProcessing {
 public:
  PostProcessing(const So2Cpg& cpg, double threshold);
  double step(double cpg_output);
  double output() const { return ramp_; }
  bool rising() const { return rising_; }

 private:
  double threshold_;
  double up_ = 0.0, down_ = 0.0;  // per-step increments
  double ramp_ = -1.0;
  bool rising_ = false;
};

}  // namespace amosclimb
