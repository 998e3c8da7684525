#pragma once
// binomial statistics for success rates; a rank test for times.
#include <vector>

namespace amosclimb {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

// wilson score interval for k successes in n trials (z = 1.96 for 95 %); exactly 0 at k = 0
// and exactly 1 at k = n
Interval wilson_interval(int k, int n, double z = 1.959963984540054);
// P(X <= k) for X ~ Binomial(n, p)
double binomial_cdf(int k, int n, double p);
// newcombe's hybrid score interval (method 10) for the difference k2/n2 - k1/n1
Interval newcombe_difference(int k1, int n1, int k2, int n2, double z = 1.959963984540054);
// fisher's exact test on the table [[k1, n1 - k1], [k2, n2 - k2]]: the two-sided p
double fisher_exact_two_sided(int k1, int n1, int k2, int n2);
// the smallest two-sided fisher p that n1 against n2 trials can give (all against none)
double fisher_smallest_p(int n1, int n2);
// mann-whitney (wilcoxon rank-sum) two-sided p of samples a and b: exact over every split of
// the pooled midranks up to 60 values, the normal approximation with tie correction beyond;
// 1 when either is empty
double mann_whitney_p(const std::vector<double>& a, const std::vector<double>& b);
// the smallest two-sided mann-whitney p that samples of n1 and n2 values can give
double mann_whitney_smallest_p(int n1, int n2);

}  // namespace amosclimb
