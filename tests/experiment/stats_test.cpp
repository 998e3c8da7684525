// binomial statistics against published worked examples; the rank test against enumeration.
#include "amosclimb/experiment/stats.hpp"

#include <gtest/gtest.h>

namespace amosclimb {
namespace {

TEST(Wilson, BoundsAreExactAtNoneAndAll) {
  EXPECT_EQ(wilson_interval(0, 20).lo, 0.0);
  EXPECT_EQ(wilson_interval(20, 20).hi, 1.0);
  EXPECT_NEAR(wilson_interval(0, 20).hi, 0.1611, 1e-4);
  EXPECT_NEAR(wilson_interval(20, 20).lo, 0.8389, 1e-4);
}

// newcombe (1998), statistics in medicine 17, 873: 56/70 vs 48/80, method 10
TEST(Newcombe, MatchesThePublishedExample) {
  const Interval d = newcombe_difference(48, 80, 56, 70);
  EXPECT_NEAR(d.lo, 0.0524, 1e-4);
  EXPECT_NEAR(d.hi, 0.3339, 1e-4);
  // the same example the other way round
  const Interval r = newcombe_difference(56, 70, 48, 80);
  EXPECT_NEAR(r.lo, -0.3339, 1e-4);
  EXPECT_NEAR(r.hi, -0.0524, 1e-4);
}

// fisher's lady tasting tea: 3 of 4 right each way, two-sided p = 0.4857
TEST(Fisher, MatchesTheTeaTasting) {
  EXPECT_NEAR(fisher_exact_two_sided(3, 4, 1, 4), 0.4857, 1e-4);
}

// the textbook table [[1, 9], [11, 3]]: two-sided p = 0.002759
TEST(Fisher, MatchesTheTextbookTable) {
  EXPECT_NEAR(fisher_exact_two_sided(1, 10, 11, 14), 0.002759, 1e-6);
  EXPECT_NEAR(fisher_exact_two_sided(20, 20, 20, 20), 1.0, 1e-12);
  EXPECT_LT(fisher_exact_two_sided(20, 20, 10, 20), 0.001);
}

TEST(Fisher, SmallestPIsAllAgainstNone) {
  EXPECT_NEAR(fisher_smallest_p(3, 3), 0.1, 1e-12);  // 2 / C(6, 3)
  EXPECT_LT(fisher_smallest_p(20, 20), 1e-10);
}

// p values enumerated over every split of the pooled midranks (python, itertools)
TEST(MannWhitney, MatchesTheEnumeratedExactP) {
  EXPECT_NEAR(mann_whitney_p({1, 2, 3}, {4, 5, 6}), 0.1, 1e-12);
  EXPECT_NEAR(mann_whitney_p({61.2, 55.0, 70.3, 66.1, 58.8}, {72.0, 70.3, 80.1, 69.0, 77.7, 90.2}),
              0.010822510822510822, 1e-12);  // a tie at 70.3
  EXPECT_NEAR(mann_whitney_p({51.8, 52.0, 49.9, 55.1}, {51.8, 53.3, 56.0, 60.2, 58.1}),
              0.12698412698412698, 1e-12);
  EXPECT_EQ(mann_whitney_p({}, {1, 2}), 1.0);
  EXPECT_NEAR(mann_whitney_p({1, 2, 3}, {1, 2, 3}), 1.0, 1e-12);
}

TEST(MannWhitney, LargeSamplesUseTheNormalApproximation) {
  std::vector<double> a, b;
  for (int i = 0; i < 40; ++i) {
    a.push_back(i);
    b.push_back(i + 10.5);
  }
  // rank sum 1255 against its mean 1620 and sd sqrt(40 x 40 x 81 / 12): z 3.512
  EXPECT_NEAR(mann_whitney_p(a, b), 0.000444390, 1e-8);
  EXPECT_NEAR(mann_whitney_p(a, a), 1.0, 1e-9);
}

TEST(MannWhitney, SmallestPIsTwoSplitsOfAll) {
  EXPECT_NEAR(mann_whitney_smallest_p(3, 3), 0.1, 1e-12);
  EXPECT_NEAR(mann_whitney_smallest_p(2, 2), 2.0 / 6, 1e-12);
}

// the largest counts an int holds: no overflow (ubsan), finite answers
TEST(Stats, LargestCountsStayFinite) {
  const int n = 2147483647;
  const Interval w = wilson_interval(n, n);
  EXPECT_EQ(w.hi, 1.0);
  EXPECT_GT(w.lo, 0.999999);
  const Interval h = wilson_interval(n / 2, n);
  EXPECT_NEAR(h.lo, 0.5, 1e-4);
  EXPECT_NEAR(h.hi, 0.5, 1e-4);
  const Interval d = newcombe_difference(n / 2, n, n / 2, n);
  EXPECT_NEAR(d.lo, 0.0, 1e-4);
  EXPECT_NEAR(d.hi, 0.0, 1e-4);
}

TEST(Stats, NoTrialsGiveTheWholeRangeNotNan) {
  const Interval d = newcombe_difference(0, 0, 1, 2);
  EXPECT_EQ(d.lo, -1.0);
  EXPECT_EQ(d.hi, 1.0);
  EXPECT_EQ(fisher_exact_two_sided(0, 0, 1, 2), 1.0);
}

}  // namespace
}  // namespace amosclimb
