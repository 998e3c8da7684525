#include "amosclimb/control/backbone_amplitude.hpp"

#include <algorithm>
#include <cmath>

#include "amosclimb/core/error.hpp"
#include "param_table.hpp"

namespace amosclimb {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

const std::vector<ParamRow<BackboneAmplitudeConfig>>& amplitude_rows() {
  using C = BackboneAmplitudeConfig;
  const C d;
  static const std::vector<ParamRow<C>> rows = {
      // off by default: on held-out 16-17 cm steps it lost climbs
      // (docs/studies/backbone_amplitude.md)
      {{"bj_adapt", 0.0, 0.0, 1.0, "-",
        "1 adapts the backbone's upward amplitude while the front is blocked, 0 off (default)"},
       nullptr,
       &C::enabled},
      {{"bj_rise_deg_s", d.rise_deg_s, 0.0, 20.0, "deg/s",
        "backbone amplitude gained per second while the front is blocked"},
       &C::rise_deg_s},
      {{"bj_relax_s", d.relax_s, 0.1, 600.0, "s",
        "time constant of the amplitude's return to 30 deg once the backbone is down"},
       &C::relax_s},
      {{"bj_max_deg", d.max_deg, 30.0, 45.0, "deg",
        "the amplitude's ceiling (the joint's upper limit, 45 deg, caps it too)"},
       &C::max_deg},
      {{"bj_us_near", d.us_near, 0.0, 1.0, "-",
        "low-passed us reading of a face still close ahead (0.75: 10 cm)"},
       &C::us_near},
      {{"bj_top_margin_deg", d.top_margin_deg, 0.0, 15.0, "deg",
        "the backbone's joint sensor within this of its command counts as at the top"},
       &C::top_margin_deg},
  };
  return rows;
}

}  // namespace

std::vector<sdk::ParamSpec> backbone_amplitude_params() {
  return param_specs(amplitude_rows());
}

BackboneAmplitudeConfig backbone_amplitude_config(const std::vector<double>& p) {
  return read_params(amplitude_rows(), p, "backbone amplitude");
}

BackboneAmplitude::BackboneAmplitude(const BackboneAmplitudeConfig& c, double control_rate_hz,
                                     double joint_upper_rad)
    : config_(c), dt_(1.0 / control_rate_hz), ceiling_(c.max_deg), amplitude_(c.base_deg) {
  // never above the joint's own limit, never below the motor mapping's top
  if (joint_upper_rad > 0) ceiling_ = std::min(ceiling_, joint_upper_rad / kRadPerDeg);
  ceiling_ = std::max(ceiling_, c.base_deg);
}

bool BackboneAmplitude::is_blocked(const sdk::Frame& s, double network_target_rad) const {
  const BackboneAmplitudeConfig& k = config_;
  // the network commands its top, and the joint sensor says the backbone is there
  const bool top = network_target_rad >= k.top_fraction * k.base_deg * kRadPerDeg;
  const double command_deg = network_target_rad / kRadPerDeg * amplitude_ / k.base_deg;
  const bool there = s.joint_angle[kBackbone] / kRadPerDeg >= command_deg - k.top_margin_deg;
  // and the face is still close ahead: the rearing has not lifted the front over it
  return top && there && us_ >= k.us_near;
}

double BackboneAmplitude::step(const sdk::Frame& s, double network_target_rad) {
  const BackboneAmplitudeConfig& k = config_;
  if (!k.enabled) return network_target_rad;
  // the face's reading, low-passed through echo drop-outs (either side)
  const double us = std::max(s.ultrasonic[0], s.ultrasonic[1]);
  us_ = k.us_lowpass * us_ + (1 - k.us_lowpass) * us;
  // the integrator: rise while blocked, relax once the backbone is down, else hold
  blocked_ = is_blocked(s, network_target_rad);
  if (blocked_) {
    amplitude_ += k.rise_deg_s * dt_;
  } else if (s.joint_angle[kBackbone] < k.down_deg * kRadPerDeg) {
    amplitude_ = k.base_deg + (amplitude_ - k.base_deg) * std::exp(-dt_ / k.relax_s);
  }
  amplitude_ = std::clamp(amplitude_, k.base_deg, ceiling_);
  // the upward part of the target scaled to the amplitude
  if (network_target_rad <= 0) return network_target_rad;
  return network_target_rad * (amplitude_ / k.base_deg);
}

}  // namespace amosclimb
