#include "amosclimb/control/backbone_control.hpp"

#include <gtest/gtest.h>

namespace amosclimb {
namespace {

double run(BackboneControl& b, const BjcInputs& in, int steps) {
  for (int i = 0; i < steps; ++i) b.step(in);
  return b.sigma_bj();
}

TEST(BackboneControl, UltrasonicLeansUp) {
  BackboneControl b{BjcConfig{}};
  EXPECT_GT(run(b, BjcInputs{1.0, 0.0, 0.0}, 100), 0.9);
  EXPECT_GT(b.neurons()[kUp], 0.9);
}

TEST(BackboneControl, FrontFeetWithoutContactSearchDown) {
  BackboneControl b{BjcConfig{}};
  EXPECT_LT(run(b, BjcInputs{0.0, 1.0, 0.0}, 100), -0.2);
  EXPECT_GT(b.neurons()[kSd], 0.5);
}

TEST(BackboneControl, MiddleFeetWithoutContactSearchUp) {
  BackboneControl b{BjcConfig{}};
  EXPECT_GT(run(b, BjcInputs{0.0, 0.0, 1.0}, 100), 0.2);
  EXPECT_GT(b.neurons()[kSu], 0.5);
}

TEST(BackboneControl, NormalisesBackToZeroAfterTheObstacle) {
  BackboneControl b{BjcConfig{}};
  run(b, BjcInputs{1.0, 0.0, 0.0}, 100);
  const double up = b.sigma_bj();
  run(b, BjcInputs{0.0, 0.0, 0.0}, 10);
  EXPECT_GT(b.neurons()[kNd], 0.0);  // the output's recurrent path drives ND
  EXPECT_LT(b.sigma_bj(), up);
  EXPECT_NEAR(run(b, BjcInputs{0.0, 0.0, 0.0}, 200), 0.0, 0.01);
  run(b, BjcInputs{0.0, 1.0, 0.0}, 100);
  run(b, BjcInputs{0.0, 0.0, 0.0}, 10);
  EXPECT_GT(b.neurons()[kNu], 0.0);
  EXPECT_NEAR(run(b, BjcInputs{0.0, 0.0, 0.0}, 200), 0.0, 0.01);
}

TEST(BackboneControl, UpInhibitsSearchingAndSearchDownInhibitsSearchUp) {
  BackboneControl b{BjcConfig{}};
  // all behaviours triggered: UP wins, SD and SU are silenced by C = -10
  run(b, BjcInputs{1.0, 1.0, 1.0}, 100);
  EXPECT_GT(b.neurons()[kUp], 0.9);
  EXPECT_EQ(b.neurons()[kSd], 0.0);
  EXPECT_EQ(b.neurons()[kSu], 0.0);
  EXPECT_EQ(b.neurons()[kNd], 0.0);
  EXPECT_GT(b.sigma_bj(), 0.9);
  // without us: SD wins over SU
  run(b, BjcInputs{0.0, 1.0, 1.0}, 100);
  EXPECT_GT(b.neurons()[kSd], 0.5);
  EXPECT_EQ(b.neurons()[kSu], 0.0);
  EXPECT_LT(b.sigma_bj(), -0.2);
}

TEST(BackboneControl, OneSwingingFrontFootIsNotALostFoothold) {
  BackboneControl b{BjcConfig{}};
  // a single step without contact, as in a swing: the memory stays below threshold
  b.step(BjcInputs{0.0, 1.0, 0.0});
  for (int i = 0; i < 20; ++i) b.step(BjcInputs{0.0, 0.0, 0.0});
  EXPECT_EQ(b.neurons()[kSd], 0.0);
}

TEST(BackboneControl, DisabledHoldsZero) {
  BjcConfig c;
  c.enabled = false;
  BackboneControl b{c};
  EXPECT_EQ(run(b, BjcInputs{1.0, 1.0, 1.0}, 50), 0.0);
}

}  // namespace
}  // namespace amosclimb
