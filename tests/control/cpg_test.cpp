#include "amosclimb/control/cpg.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace amosclimb {
namespace {

// upward zero crossings of the free-running oscillator after a warm-up
double measured_period(double mi, double* amplitude_spread) {
  So2Cpg cpg(mi);
  std::vector<int> ups;
  double prev = cpg.output(0), lo = 1e9, hi = -1e9;
  for (int t = 0; t < 3000; ++t) {
    cpg.step();
    const double o = cpg.output(0);
    if (t > 500 && prev < 0 && o >= 0) ups.push_back(t);
    prev = o;
    if (t > 1000) {
      // peak of each later cycle: track the spread of maxima via a running max/min of |o|
      hi = std::max(hi, o);
      lo = std::min(lo, o);
    }
  }
  if (amplitude_spread) *amplitude_spread = hi + lo;  // symmetric oscillation: max + min ~ 0
  return static_cast<double>(ups.back() - ups.front()) / (ups.size() - 1);
}

TEST(So2Cpg, WaveGaitPeriodIsAbout87Steps) {
  EXPECT_NEAR(measured_period(0.03, nullptr), 87.5, 1.0);
  EXPECT_NEAR(So2Cpg(0.03).period_steps(), 87.5, 1.0);
}

TEST(So2Cpg, PeriodShrinksWithMi) {
  EXPECT_NEAR(measured_period(0.08, nullptr), 50.9, 1.0);
  EXPECT_NEAR(measured_period(0.18, nullptr), 30.4, 1.0);
}

TEST(So2Cpg, AmplitudeIsStableAndSymmetric) {
  So2Cpg cpg(0.03);
  double first_max = 0, last_max = 0;
  for (int t = 0; t < 4000; ++t) {
    cpg.step();
    if (t > 1000 && t < 1200) first_max = std::max(first_max, cpg.output(0));
    if (t > 3800) last_max = std::max(last_max, cpg.output(0));
  }
  EXPECT_NEAR(first_max, 0.877, 0.01);
  EXPECT_NEAR(first_max, last_max, 1e-3);
  double spread = 0;
  measured_period(0.03, &spread);
  EXPECT_NEAR(spread, 0.0, 1e-3);
}

TEST(PostProcessing, RampRisesInSwingAndSpansMinusOneToOne) {
  So2Cpg cpg(0.03);
  PostProcessing pp(cpg, 0.85);
  double lo = 1e9, hi = -1e9;
  int rising = 0, total = 0;
  for (int t = 0; t < 2000; ++t) {
    cpg.step();
    pp.step(cpg.output(0));
    if (t < 500) continue;
    lo = std::min(lo, pp.output());
    hi = std::max(hi, pp.output());
    rising += pp.rising();
    ++total;
  }
  EXPECT_NEAR(lo, -1.0, 0.05);
  EXPECT_NEAR(hi, 1.0, 0.05);
  // the wave gait's swing: about a sixth of the cycle
  EXPECT_NEAR(static_cast<double>(rising) / total, 1.0 / 6.0, 0.02);
}

}  // namespace
}  // namespace amosclimb
