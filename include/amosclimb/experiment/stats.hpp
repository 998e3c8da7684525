#pragma once
// binomial statistics for success rates.

namespace amosclimb {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

// wilson score interval for k successes in n trials (z = 1.96 for 95 %)
Interval wilson_interval(int k, int n, double z = 1.959963984540054);
// P(X <= k) for X ~ Binomial(n, p)
double binomial_cdf(int k, int n, double p);

}  // namespace amosclimb
