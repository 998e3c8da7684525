#pragma once
// backbone joint control (paper Fig. 3): five linear-threshold behaviour neurons in a
// hierarchy (UP > SD > SU > ND, NU; inhibition C) and a linear output neuron sigma_bj.
#include <array>

namespace amosclimb {

struct BjcConfig {
  bool enabled = true;
  double c = -10.0;               // inhibition between behaviours (paper)
  double a = 1.0;                 // weight of up-driving behaviours (paper)
  double b = -1.0;                // weight of down-driving behaviours (paper)
  double up_threshold = 0.5;      // preprocessed us that starts rearing
  double up_gain = 2.0;           // UP = max(0, up_gain * (us - up_threshold)), full lean at us 1
  double contact_lowpass = 0.8;   // fc memory so one swinging foot is not a lost contact
  double search_threshold = 0.9;  // low-passed loss of contact that starts SD / SU (~0.5 s)
  double leak = 0.93;             // output self-connection: sigma(t+1) = leak sigma + (1-leak) sum
  double normalise_gain = 1.0;
};

struct BjcInputs {
  double us = 0.0;                // preprocessed us, 0..1
  double front_no_contact = 0.0;  // both front legs: 0 contact .. 1 no contact
  double middle_no_contact = 0.0;
};

class BackboneControl {
 public:
  explicit BackboneControl(const BjcConfig& c) : config_(c) {}
  double step(const BjcInputs& in);
  double sigma_bj() const { return sigma_bj_; }
  // behaviour neuron outputs: UP, SD, SU, ND, NU
  const std::array<double, 5>& neurons() const { return neurons_; }
  double front_memory() const { return front_; }
  double middle_memory() const { return middle_; }

 private:
  BjcConfig config_;
  std::array<double, 5> neurons_{};
  double front_ = 0.0, middle_ = 0.0;
  double sigma_bj_ = 0.0;
};

enum BjcNeuron { kUp = 0, kSd, kSu, kNd, kNu };

}  // namespace amosclimb
