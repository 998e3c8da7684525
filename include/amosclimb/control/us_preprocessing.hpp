#pragma once
// ultrasonic preprocessing (paper IV.A): a recurrent sigmoid neuron whose hysteresis holds
// the detection on after the echo weakens, so the backbone stays up longer than the stimulus.
namespace amosclimb {

struct UsPreprocessingConfig {
  bool enabled = true;
  // switches on near us = 0.39 (24 cm) and, with the echo gone, passes the saddle-node
  // ghost of its lost upper state slowly: about 1.5 s more on (see the unit test)
  double w_input = 4.8;  // from the stronger of the two us signals
  double w_self = 7.0;   // recurrent weight (> 4 makes the neuron bistable)
  double bias = -4.24;
};

class UsPreprocessing {
 public:
  explicit UsPreprocessing(const UsPreprocessingConfig& c) : config_(c) {}
  // us in 0..1; returns the neuron's output in 0..1 (the raw max when disabled)
  double step(double us_left, double us_right);
  double output() const { return output_; }

 private:
  UsPreprocessingConfig config_;
  double output_ = 0.0;
};

}  // namespace amosclimb
