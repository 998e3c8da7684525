// binomial statistics against published worked examples.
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

}  // namespace
}  // namespace amosclimb
