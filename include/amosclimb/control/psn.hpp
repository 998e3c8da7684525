#pragma once
// phase switching network: cpg signals in, the CTr and FTi drive out (tanh neurons).
// the switch input selects which cpg channel times the swing; 0 = normal walking.
#include "amosclimb/control/neural_net.hpp"

namespace amosclimb {

struct PsnOutput {
  double ctr = -1.0;  // +1 swing (femur up) .. -1 stance
  double fti = -1.0;
};

class Psn {
 public:
  explicit Psn(double swing_threshold);
  PsnOutput step(double c0, double c1, double phase_switch);
  PsnOutput output() const;
  const NeuralNet& net() const { return net_; }

 private:
  // neurons: 0 c0, 1 c1, 2 switch, 3 gate c0, 4 gate c1, 5 ctr, 6 fti
  NeuralNet net_;
};

}  // namespace amosclimb
