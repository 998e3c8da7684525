#include "amosclimb/control/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace amosclimb {
namespace {

// a synthetic recorded sensor sequence: noisy contacts, an obstacle echo, ir hits
std::vector<SensorFrame> recorded_sequence() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<SensorFrame> seq(600);
  for (size_t t = 0; t < seq.size(); ++t) {
    SensorFrame& f = seq[t];
    f.time = t * 0.05;
    for (int leg = 0; leg < kLegs; ++leg) {
      f.fc[leg] = u(rng) < 0.8 ? -1.0 : 1.0;
      f.ir[leg] = u(rng) < 0.1 ? u(rng) : 0.0;
    }
    f.us[0] = t > 200 && t < 300 ? 0.6 : 0.0;
    f.us[1] = f.us[0] * 0.9;
  }
  return seq;
}

std::vector<MotorCommand> replay(const std::vector<SensorFrame>& seq) {
  auto c = make_controller(ControllerConfig{});
  c->reset(1, sdk::Context{});
  std::vector<MotorCommand> out;
  for (const auto& f : seq) out.push_back(MotorCommand{c->step(controller_frame(f))});
  return out;
}

TEST(Controller, SameSensorsGiveTheSameMotorOutputsEveryTime) {
  const auto seq = recorded_sequence();
  const auto a = replay(seq), b = replay(seq);
  ASSERT_EQ(a.size(), b.size());
  for (size_t t = 0; t < a.size(); ++t) {
    for (int j = 0; j < kJoints; ++j) ASSERT_EQ(a[t].target[j], b[t].target[j]) << t << " " << j;
  }
}

TEST(Controller, EchoRaisesTheBackbone) {
  const auto seq = recorded_sequence();
  const auto out = replay(seq);
  EXPECT_NEAR(out[150].target[kBackbone], 0.0, 0.05);
  EXPECT_GT(out[290].target[kBackbone], 0.4);  // rad: leaning up
}

TEST(Controller, TargetsStayFiniteAndSignalsMatchNames) {
  auto c = make_controller(ControllerConfig{});
  c->reset(1, sdk::Context{});
  const std::vector<std::string> names = c->signal_names();
  for (const auto& f : recorded_sequence()) {
    const sdk::Targets m = c->step(controller_frame(f));
    for (double t : m) ASSERT_TRUE(std::isfinite(t));
  }
  std::vector<double> values;
  c->signal_values(values);
  EXPECT_EQ(names.size(), values.size());
}

TEST(Controller, StandHoldsTheStancePosture) {
  ControllerConfig cfg;
  cfg.type = "stand";
  auto c = make_controller(cfg);
  c->reset(1, sdk::Context{});
  const sdk::Targets m = c->step(sdk::Frame{});
  const MotorCommand p = stance_posture(cfg.motors);
  for (int j = 0; j < kJoints; ++j) EXPECT_EQ(m[j], p.target[j]);
  EXPECT_NEAR(p.target[joint_id(kR1, kCTr)] * 180 / M_PI, 30.0, 1e-9);
}

}  // namespace
}  // namespace amosclimb
