#include "amosclimb/experiment/stats.hpp"

#include <algorithm>
#include <cmath>

namespace amosclimb {
namespace {

// counts are widened before any sum or product: 2147483647 x 2 must not overflow
double log_choose(double n, double k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

Interval wilson_interval(int k, int n, double z) {
  if (n <= 0) return {};
  const double nd = n, p = static_cast<double>(k) / nd, z2 = z * z;
  const double centre = (p + z2 / (2 * nd)) / (1 + z2 / nd);
  const double half = z * std::sqrt(p * (1 - p) / nd + z2 / (4 * nd * nd)) / (1 + z2 / nd);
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
  // read_summary bounds n by kMaxCellTrials, so this loop is short
  double sum = 0.0;
  for (long i = 0; i <= k; ++i)
    sum += std::exp(log_choose(n, i) + i * std::log(p) + (n - i) * std::log1p(-p));
  return std::min(1.0, sum);
}

Interval newcombe_difference(int k1, int n1, int k2, int n2, double z) {
  if (n1 <= 0 || n2 <= 0) return {-1.0, 1.0};
  const double p1 = static_cast<double>(k1) / n1, p2 = static_cast<double>(k2) / n2;
  const Interval w1 = wilson_interval(k1, n1, z), w2 = wilson_interval(k2, n2, z);
  const double d = p2 - p1;
  return {d - std::hypot(p2 - w2.lo, w1.hi - p1), d + std::hypot(w2.hi - p2, p1 - w1.lo)};
}

double fisher_exact_two_sided(int k1, int n1, int k2, int n2) {
  // hypergeometric over the first row's successes with the margins fixed
  if (n1 <= 0 || n2 <= 0) return 1.0;
  const long successes = static_cast<long>(k1) + k2, total = static_cast<long>(n1) + n2;
  const auto log_p = [&](long a) {
    return log_choose(n1, a) + log_choose(n2, successes - a) - log_choose(total, successes);
  };
  const double observed = log_p(k1);
  double p = 0.0;
  for (long a = std::max(0L, successes - n2); a <= std::min<long>(n1, successes); ++a) {
    const double lp = log_p(a);
    if (lp <= observed + 1e-7) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

double fisher_smallest_p(int n1, int n2) {
  if (n1 < 1 || n2 < 1) return 1.0;
  return std::min(fisher_exact_two_sided(n1, n1, 0, n2), fisher_exact_two_sided(0, n1, n2, n2));
}

namespace {

// doubled midranks of the pooled values: integers, ties share their mean rank
std::vector<long> doubled_ranks(std::vector<double> pooled, const std::vector<double>& values) {
  std::sort(pooled.begin(), pooled.end());
  std::vector<long> ranks;
  for (double v : values) {
    const auto lo = std::lower_bound(pooled.begin(), pooled.end(), v) - pooled.begin();
    const auto hi = std::upper_bound(pooled.begin(), pooled.end(), v) - pooled.begin();
    ranks.push_back(lo + hi + 1);  // 2 x ((lo + 1) + hi) / 2
  }
  return ranks;
}

// P(|W - mean| >= |w - mean|) over every choice of n1 of the pooled ranks
double exact_rank_sum_p(const std::vector<long>& pooled, int n1, long w) {
  long total = 0;
  for (long r : pooled) total += r;
  // count[k][s]: subsets of k ranks summing to s, as probabilities' numerators
  std::vector<std::vector<double>> count(n1 + 1, std::vector<double>(total + 1, 0.0));
  count[0][0] = 1.0;
  for (long r : pooled) {
    for (int k = n1; k >= 1; --k) {
      for (long s = total; s >= r; --s) count[k][s] += count[k - 1][s - r];
    }
  }
  double all = 0.0, extreme = 0.0;
  const double mean = static_cast<double>(total) * n1 / pooled.size();
  const double observed = std::abs(w - mean);
  for (long s = 0; s <= total; ++s) {
    all += count[n1][s];
    if (std::abs(s - mean) >= observed - 1e-9) extreme += count[n1][s];
  }
  return all > 0 ? std::min(1.0, extreme / all) : 1.0;
}

}  // namespace

double mann_whitney_p(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return 1.0;
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<long> ranks = doubled_ranks(pooled, pooled);
  long w = 0;
  for (size_t i = 0; i < a.size(); ++i) w += ranks[i];
  const int n1 = static_cast<int>(a.size()), n = static_cast<int>(pooled.size());
  if (n <= 60) return exact_rank_sum_p(ranks, n1, w);
  // normal approximation on the doubled ranks, with the tie correction
  const double n2 = n - n1, mean = n1 * (n + 1.0);
  double ties = 0.0;
  std::vector<double> sorted = pooled;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double var = 4.0 * n1 * n2 / 12.0 * ((n + 1.0) - ties / (static_cast<double>(n) * (n - 1)));
  if (!(var > 0)) return 1.0;
  const double z = std::abs(w - mean) / std::sqrt(var);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

double mann_whitney_smallest_p(int n1, int n2) {
  if (n1 < 1 || n2 < 1) return 1.0;
  // two of the C(n1 + n2, n1) splits are as extreme as all of a below all of b
  return std::min(1.0, 2.0 * std::exp(log_choose(n1 + n2, n1) * -1.0));
}

}  // namespace amosclimb
