#pragma once
// ultrasonic preprocessing (paper IV.A): a recurrent sigmoid neuron whose hysteresis holds
// the detection on after the echo weakens, so the backbone stays up longer than the stimulus.
namespace amosclimb {

struct UsPreprocessingConfig {
  bool enabled = true;
  // bistable with w_self 7: switches on when us rises past 0.35 (about 26 cm) and off only
  // when it falls below 0.10 (36 cm), above the sensor noise (0.02), so the detection
  // outlasts the strong echo; the tangent points of a - 7 sigma(a) give both levels
  double w_input = 5.79;  // from the stronger of the two us signals
  double w_self = 7.0;    // recurrent weight (> 4 makes the neuron bistable)
  double bias = -4.80;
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
