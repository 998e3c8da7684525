// the adaptive limit search on synthetic success curves (no physics).
#include "amosclimb/experiment/limit.hpp"
#include "amosclimb/experiment/report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace amosclimb {
namespace {

// a robot whose success rate falls logistically with height
struct SyntheticRobot {
  double h50 = 0.142, scale = 0.004;  // [m]
  Rng rng;
  std::vector<bool> operator()(const std::vector<double>& heights) {
    std::vector<bool> out;
    for (double h : heights) {
      const double p = 1.0 / (1.0 + std::exp((h - h50) / scale));
      out.push_back(std::uniform_real_distribution<double>(0, 1)(rng) < p);
    }
    return out;
  }
};

TEST(Logistic, FitRecoversAKnownCurve) {
  std::vector<HeightCount> counts;
  for (int mm = 120; mm <= 160; mm += 5) {
    const double h = mm / 1000.0;
    const double p = 1.0 / (1.0 + std::exp((h - 0.14) / 0.005));
    counts.push_back({h, static_cast<int>(std::round(1000 * p)), 1000});
  }
  const LogisticFit f = fit_logistic(counts);
  ASSERT_TRUE(f.valid);
  const auto h50 = height_at(f, 0.5);
  ASSERT_TRUE(h50);
  EXPECT_NEAR(h50->height_m, 0.14, 2e-4);
  const auto h95 = height_at(f, 0.95);
  EXPECT_NEAR(h95->height_m, 0.14 - 0.005 * std::log(19.0), 5e-4);
}

TEST(Limit, RecoversH50WithinItsIntervalNineTimesInTen) {
  LimitConfig c;
  c.lo_m = 0.09;
  c.hi_m = 0.20;
  int covered = 0, converged = 0, trials = 0;
  for (int seed = 0; seed < 100; ++seed) {
    SyntheticRobot robot;
    robot.rng.seed(seed);
    const LimitResult r = search_limit(c, {0.5, 0.95}, std::ref(robot));
    ASSERT_FALSE(r.estimates.empty()) << seed;
    const auto& h50 = r.estimates.front();
    if (h50.interval.lo <= robot.h50 && robot.h50 <= h50.interval.hi) ++covered;
    converged += r.converged;
    trials += r.trials;
  }
  EXPECT_GE(covered, 90);
  EXPECT_GE(converged, 95);
  // a 1 cm grid over 9..20 cm with 20 trials per height spends 240
  EXPECT_LT(trials / 100.0, 240);
  std::printf("limit: h50 covered %d/100, converged %d/100, mean trials %.1f\n", covered, converged,
              trials / 100.0);
}

TEST(Limit, ReportsNoCurveWhenEverythingClimbs) {
  LimitConfig c;
  c.min_trials = 20;
  c.max_trials = 40;
  const LimitResult r = search_limit(
      c, {0.5}, [](const std::vector<double>& h) { return std::vector<bool>(h.size(), true); });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.note, "trial budget spent");
  EXPECT_LE(r.trials, 40);
}

// the plot draws the fitted curve over the range searched, so limit.json records it
TEST(Limit, RecordsTheSearchedRange) {
  LimitConfig c;
  c.lo_m = 0.05;
  c.hi_m = 0.4;
  c.min_trials = 20;
  c.max_trials = 40;
  const LimitResult r = search_limit(
      c, {0.5}, [](const std::vector<double>& h) { return std::vector<bool>(h.size(), true); });
  EXPECT_EQ(r.lo_m, 0.05);
  EXPECT_EQ(r.hi_m, 0.4);
  EXPECT_NE(limit_result_json(r, 0.175).find("\"search_range_m\": [\n    0.05,\n    0.4\n  ]"),
            std::string::npos)
      << limit_result_json(r, 0.175);
}

}  // namespace
}  // namespace amosclimb
