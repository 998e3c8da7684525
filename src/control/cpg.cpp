#include "amosclimb/control/cpg.hpp"

#include <algorithm>

namespace amosclimb {
namespace {

constexpr int kWarmup = 600;
constexpr int kMeasure = 2000;

// a fresh oscillator started from the usual small activity
NeuralNet make_so2(double mi) {
  NeuralNet net(2, Transfer::kTanh);
  net.set_weight(0, 0, 1.4);
  net.set_weight(1, 1, 1.4);
  net.set_weight(0, 1, 0.18 + mi);
  net.set_weight(1, 0, -(0.18 + mi));
  net.set_activity(0, 0.1);
  net.set_activity(1, 0.1);
  return net;
}

}  // namespace

So2Cpg::So2Cpg(double mi) : net_(make_so2(mi)), mi_(mi) {
  // measure the period from upward zero crossings of a copy
  NeuralNet probe = make_so2(mi);
  int first = -1, last = -1, crossings = 0;
  double prev = probe.output(0);
  for (int t = 0; t < kWarmup + kMeasure; ++t) {
    probe.step();
    const double o = probe.output(0);
    if (t >= kWarmup && prev < 0.0 && o >= 0.0) {
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
    prev = o;
  }
  period_ = crossings > 1 ? static_cast<double>(last - first) / (crossings - 1) : 0.0;
}

void So2Cpg::step() {
  net_.step();
}

double So2Cpg::fraction_above(double threshold) const {
  NeuralNet probe = make_so2(mi_);
  int above = 0;
  for (int t = 0; t < kWarmup + kMeasure; ++t) {
    probe.step();
    if (t >= kWarmup && probe.output(0) >= threshold) ++above;
  }
  return static_cast<double>(above) / kMeasure;
}

PostProcessing::PostProcessing(const So2Cpg& cpg, double threshold) : threshold_(threshold) {
  const double period = std::max(cpg.period_steps(), 2.0);
  const double f = std::clamp(cpg.fraction_above(threshold), 0.02, 0.98);
  up_ = 2.0 / (period * f);
  down_ = 2.0 / (period * (1.0 - f));
}

double PostProcessing::step(double cpg_output) {
  rising_ = cpg_output >= threshold_;
  ramp_ = std::clamp(ramp_ + (rising_ ? up_ : -down_), -1.0, 1.0);
  return ramp_;
}

}  // namespace amosclimb
