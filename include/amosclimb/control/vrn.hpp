#pragma once
// velocity regulating network: seven tanh neurons approximating x * y, so a steering input y
// in [-1, 1] scales and reverses the TC drive x (Manoonpong's weights 1.7246, -2.48285, 0.5).
#include "amosclimb/control/neural_net.hpp"

namespace amosclimb {

class Vrn {
 public:
  Vrn();
  // x: tc drive, y: steering input; returns the output neuron after one update
  double step(double x, double y);
  double output() const { return net_.output(6); }

 private:
  // neurons: 0 x, 1 y, 2..5 hidden, 6 output
  NeuralNet net_;
};

}  // namespace amosclimb
