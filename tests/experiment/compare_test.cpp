// compare: cell by cell, the levels of one key, times with the rank test, what differs, and
// the warning when n cannot show a difference.
#include "amosclimb/experiment/compare.hpp"

#include <gtest/gtest.h>

#include "amosclimb/core/error.hpp"
#include "amosclimb/core/time_text.hpp"

namespace amosclimb {
namespace {

CellSummary cell(const Values& v, int successes, int trials) {
  CellSummary c;
  c.values = v;
  c.trials = trials;
  c.successes = successes;
  c.rate = static_cast<double>(successes) / trials;
  return c;
}

TrialRecord climb(const Values& v, int index, double t) {
  TrialRecord r;
  r.cell = v;
  r.index = index;
  r.result.outcome = Outcome::kClimbed;
  r.result.time_to_climb_s = t;
  return r;
}

// a 2 x 2 sweep: height x bjc on/off
SweepSummary two_by_two() {
  SweepSummary s;
  s.experiment = "e";
  s.keys = {kHeightKey, "controller.bjc.enabled"};
  s.cells = {cell({{kHeightKey, "0.11"}, {"controller.bjc.enabled", "true"}}, 3, 3),
             cell({{kHeightKey, "0.11"}, {"controller.bjc.enabled", "false"}}, 3, 3),
             cell({{kHeightKey, "0.13"}, {"controller.bjc.enabled", "true"}}, 3, 3),
             cell({{kHeightKey, "0.13"}, {"controller.bjc.enabled", "false"}}, 1, 3)};
  return s;
}

TEST(CompareLevels, HoldsTheOtherKeysAndContrastsEachLevelWithTheFirst) {
  const Comparison c = compare_levels(two_by_two(), "controller.bjc.enabled");
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[0].label, "true vs false");
  EXPECT_EQ(c.rows[0].a_successes, 3);
  EXPECT_EQ(c.rows[0].b_successes, 3);
  EXPECT_EQ(c.rows[1].b_successes, 1);
  EXPECT_NEAR(c.rows[1].difference, -2.0 / 3, 1e-12);
  const std::string table = comparison_table(c, "out/e", "");
  EXPECT_NE(table.find("height 13 cm, controller.bjc.enabled true vs false"), std::string::npos)
      << table;
}

TEST(CompareLevels, RefusesAKeyTheSweepDoesNotVary) {
  try {
    compare_levels(two_by_two(), "controller.gait");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--by controller.gait: error: the sweep does not vary 'controller.gait' (it varies "
              "world.step_obstacle.height, controller.bjc.enabled)");
  }
}

TEST(Compare, TimesToClimbGetTheirMediansAndARankTest) {
  const Values v{{kHeightKey, "0.13"}};
  SweepSummary a, b;
  a.keys = b.keys = {kHeightKey};
  a.cells = {cell(v, 3, 3)};
  b.cells = {cell(v, 3, 3)};
  Comparison c = compare_summaries(a, b);
  add_times(c, {climb(v, 0, 50.0), climb(v, 1, 52.0), climb(v, 2, 51.0)},
            {climb(v, 0, 60.0), climb(v, 1, 62.0), climb(v, 2, 61.0)});
  ASSERT_TRUE(c.rows[0].a_ttc_median && c.rows[0].b_ttc_median && c.rows[0].ttc_p);
  EXPECT_EQ(*c.rows[0].a_ttc_median, 51.0);
  EXPECT_EQ(*c.rows[0].b_ttc_median, 61.0);
  EXPECT_NEAR(*c.rows[0].ttc_p, 0.1, 1e-12);  // all of a below all of b: 2 / C(6, 3)
  add_sample_size_warnings(c, 0.05);
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_EQ(c.warnings[0],
            "warning: with n = 3 and 3 trials no difference in rate can reach p < 0.05 (the "
            "smallest possible p is 0.100); run more trials");
  EXPECT_EQ(c.warnings[1],
            "warning: with 3 and 3 climbs no difference in time to climb can reach p < 0.05 (the "
            "smallest possible p is 0.100)");
  const std::string table = comparison_table(c, "A", "B");
  EXPECT_NE(table.find("51.0 s    61.0 s    +10.0 s   0.1000"), std::string::npos) << table;
}

TEST(Compare, NoWarningWhereNCanShowADifference) {
  const Values v{{kHeightKey, "0.13"}};
  SweepSummary a, b;
  a.keys = b.keys = {kHeightKey};
  a.cells = {cell(v, 20, 20)};
  b.cells = {cell(v, 10, 20)};
  Comparison c = compare_summaries(a, b);
  add_sample_size_warnings(c, 0.05);
  EXPECT_TRUE(c.warnings.empty());
}

TEST(Compare, SaysWhatDiffers) {
  const auto d = value_differences({{"trials", "3"}, {"controller.bjc.enabled", "true"}, {"seed", "1"}},
                                   {{"trials", "3"}, {"controller.bjc.enabled", "false"}, {"x", "1"}});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "controller.bjc.enabled: true -> false");
  EXPECT_EQ(d[1], "seed: 1 -> (not set)");
  EXPECT_EQ(d[2], "x: (not set) -> 1");
  const Values flat = flatten_yaml("a: {b: 1, c: [1, 2]}\nd: [{e: x}]\n");
  ASSERT_EQ(flat.size(), 3u);
  EXPECT_EQ(flat[0], (std::pair<std::string, std::string>{"a.b", "1"}));
  EXPECT_EQ(flat[1], (std::pair<std::string, std::string>{"a.c", "[1, 2]"}));
  EXPECT_EQ(flat[2], (std::pair<std::string, std::string>{"d[0].e", "x"}));
}

TEST(CompareJson, WritesCellValuesAsNumbers) {
  SweepSummary a;
  a.keys = {kHeightKey, "controller.gait"};
  a.cells = {cell({{kHeightKey, "0.13"}, {"controller.gait", "wave"}}, 3, 3)};
  const std::string j = comparison_json(compare_summaries(a, a));
  EXPECT_NE(j.find("\"world.step_obstacle.height\": 0.13"), std::string::npos) << j;
  EXPECT_NE(j.find("\"controller.gait\": \"wave\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"mann_whitney_p\": null"), std::string::npos) << j;
}

TEST(TimeText, TimesAreRoundedToThePhysicsStep) {
  double t = 0.0;
  for (int i = 0; i < 6732; ++i) t += 0.01;
  EXPECT_NE(t, 67.32);  // the sum carries float noise
  EXPECT_EQ(round_to_step(t, 0.01), 67.32);
  EXPECT_EQ(seconds_text(round_to_step(t, 0.01)), "67.32");
  EXPECT_EQ(round_to_step(0.0125 * 3 + 1e-13, 0.0125), 0.0375);
  EXPECT_EQ(seconds_text(30.0), "30");
  EXPECT_EQ(seconds_text(0.5), "0.5");
}

}  // namespace
}  // namespace amosclimb
