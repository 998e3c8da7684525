#include "amosclimb/experiment/stats.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {
namespace {

double log_choose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

Interval wilson_interval(int k, int n, double z) {
  if (n <= 0) return {};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  Interval w{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (k <= 0) w.lo = 0.0;  // the bound is 0 exactly; rounding leaves about 1e-17
  if (k >= n) w.hi = 1.0;
  return w;
}

double binomial_cdf(int k, int n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  if (p <= 0) return 1.0;
  if (p >= 1) return 0.0;
  double sum = 0.0;
  for (int i = 0; i <= k; ++i)
    sum += std::exp(log_choose(n, i) + i * std::log(p) + (n - i) * std::log1p(-p));
  return std::min(1.0, sum);
}

Interval newcombe_difference(int k1, int n1, int k2, int n2, double z) {
  const double p1 = static_cast<double>(k1) / n1, p2 = static_cast<double>(k2) / n2;
  const Interval w1 = wilson_interval(k1, n1, z), w2 = wilson_interval(k2, n2, z);
  const double d = p2 - p1;
  return {d - std::hypot(p2 - w2.lo, w1.hi - p1), d + std::hypot(w2.hi - p2, p1 - w1.lo)};
}

double fisher_exact_two_sided(int k1, int n1, int k2, int n2) {
  // hypergeometric over the first row's successes with the margins fixed
  const int successes = k1 + k2, total = n1 + n2;
  const auto log_p = [&](int a) {
    return log_choose(n1, a) + log_choose(n2, successes - a) - log_choose(total, successes);
  };
  const double observed = log_p(k1);
  double p = 0.0;
  for (int a = std::max(0, successes - n2); a <= std::min(n1, successes); ++a) {
    const double lp = log_p(a);
    if (lp <= observed + 1e-7) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

}  // namespace amosclimb
