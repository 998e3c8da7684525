#include "amosclimb/control/backbone_control.hpp"

#include <algorithm>

namespace amosclimb {
namespace {
double linear_threshold(double a) {
  return std::max(0.0, a);
}
}  // namespace

double BackboneControl::step(const BjcInputs& in) {
  const BjcConfig& k = config_;
  if (!k.enabled) return sigma_bj_ = 0.0;
  // contact memories: a short low-pass so one foot in swing is not a lost foothold
  front_ = k.contact_lowpass * front_ + (1 - k.contact_lowpass) * in.front_no_contact;
  middle_ = k.contact_lowpass * middle_ + (1 - k.contact_lowpass) * in.middle_no_contact;
  // behaviour neurons, each inhibited (c) by those above it in the hierarchy
  const double up = std::min(1.0, linear_threshold(k.up_gain * (in.us - k.up_threshold)));
  const double up_on = up > 0 ? 1.0 : 0.0;
  const double sd = linear_threshold(front_ - k.search_threshold + k.c * up_on);
  const double sd_on = sd > 0 ? 1.0 : 0.0;
  const double su = linear_threshold(middle_ - k.search_threshold + k.c * (up_on + sd_on));
  const double su_on = su > 0 ? 1.0 : 0.0;
  const double busy = k.c * (up_on + sd_on + su_on);
  // normalising: recurrent from the output, pulls sigma_bj back to 0
  const double nd = linear_threshold(k.normalise_gain * sigma_bj_ + busy);
  const double nu = linear_threshold(-k.normalise_gain * sigma_bj_ + busy);
  neurons_ = {up, sd / (1 - k.search_threshold), su / (1 - k.search_threshold), nd, nu};
  // output: a leaky linear neuron over the combined behaviours (a up, b down)
  const double drive = k.a * (neurons_[kUp] + neurons_[kSu] + nu) + k.b * (neurons_[kSd] + nd);
  sigma_bj_ = std::clamp(k.leak * sigma_bj_ + (1 - k.leak) * drive, -1.0, 1.0);
  return sigma_bj_;
}

}  // namespace amosclimb
