// two controllers that are not the paper's: stand (holds the stance posture) and
// open_loop_wave (a fixed wave gait from a clock, no sensor feedback, no reflexes, no backbone).
#include <cmath>

#include "amosclimb/control/controller.hpp"

namespace amosclimb {
namespace {

// holds the stance posture: every leg at its stance signals, backbone straight
class StandController : public sdk::Controller {
 public:
  explicit StandController(const ControllerConfig& c) : posture_(stance_posture(c.motors)) {}
  void reset(std::uint64_t, const sdk::Context&) override {}
  sdk::Targets step(const sdk::Frame&) override { return posture_.target; }

 private:
  MotorCommand posture_;
};

enum WaveParam { kPeriod, kSwingShare, kStride, kLift };

// a wave gait from a clock: legs swing one at a time, hind to front, right then left; each
// swing lifts the leg (CTr, FTi) and brings the coxa forward, each stance pushes it back
class OpenLoopWave : public sdk::Controller {
 public:
  explicit OpenLoopWave(const ControllerConfig& c) : motors_(c.motors) {}

  void reset(std::uint64_t, const sdk::Context& context) override {
    period_s_ = context.params[kPeriod];
    swing_share_ = context.params[kSwingShare];
    stride_ = context.params[kStride];
    lift_ = context.params[kLift];
    step_s_ = 1.0 / context.control_rate_hz;
    steps_ = 0;
  }

  sdk::Targets step(const sdk::Frame&) override {
    // the clock counts control steps, so the gait never depends on the readings
    const double t = steps_++ * step_s_;
    static constexpr int slot[kLegs] = {2, 1, 0, 5, 4, 3};  // R3 swings first, L1 last
    PreMotor p;
    for (int leg = 0; leg < kLegs; ++leg) {
      const double phase = std::fmod(t / period_s_ + slot[leg] / 6.0, 1.0);
      if (phase < swing_share_) {
        const double u = phase / swing_share_;  // 0 .. 1 through the swing
        p.tc[leg] = stride_ * -std::cos(M_PI * u);
        p.ctr[leg] = -1.0 + 2.0 * lift_ * std::sin(M_PI * u);
        p.fti[leg] = p.ctr[leg];
      } else {
        const double u = (phase - swing_share_) / (1.0 - swing_share_);
        p.tc[leg] = stride_ * (1.0 - 2.0 * u);
        p.ctr[leg] = -1.0;
        p.fti[leg] = -1.0;
      }
    }
    return map_motors(p, motors_).target;
  }

 private:
  MotorMappingConfig motors_;
  double period_s_ = 4.4, swing_share_ = 1.0 / 6.0, stride_ = 1.0, lift_ = 1.0, step_s_ = 0.05;
  long steps_ = 0;
};

}  // namespace

std::vector<sdk::ParamSpec> open_loop_wave_params() {
  return {{"period_s", 4.4, 0.5, 60.0, "s", "gait cycle (the paper's wave gait: about 4.4 s)"},
          {"swing_share", 1.0 / 6.0, 0.05, 0.5, "-", "share of the cycle a leg swings"},
          {"stride", 1.0, 0.0, 1.0, "-", "coxa swing as a share of its mapped range"},
          {"lift", 1.0, 0.0, 1.0, "-", "leg lift in swing as a share of its mapped range"}};
}

std::unique_ptr<sdk::Controller> make_stand_controller(const ControllerConfig& config) {
  return std::make_unique<StandController>(config);
}

std::unique_ptr<sdk::Controller> make_open_loop_wave(const ControllerConfig& config) {
  return std::make_unique<OpenLoopWave>(config);
}

}  // namespace amosclimb
