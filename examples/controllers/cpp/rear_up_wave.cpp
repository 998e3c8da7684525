// A climbing controller as a C++ plug-in: a clock-driven wave gait that rears its backbone up
// while the ultrasonic sensors see something ahead, then bends it down to bring the rear up.
// Not the paper's controller: a small example of the SDK (the same as ../rear_up_wave.py).
//
// Build it against an installed amosclimb (find_package only; see CMakeLists.txt here):
//   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build
// Run and score it:
//   amosclimb run step_09cm --set controller.type=plugin
//       --set controller.plugin=build/librear_up_wave.so     (one line)
//   amosclimb bench --set controller.type=plugin
//       --set controller.plugin=$PWD/build/librear_up_wave.so --quick     (one line)
#include <algorithm>
#include <cmath>

#include "amosclimb/sdk/controller.hpp"

namespace {

using amosclimb::sdk::Context;
using amosclimb::sdk::Frame;
using amosclimb::sdk::Targets;

constexpr int kBackbone = 18;
// the built-in motor mapping: angle = mid + half * signal [deg], per joint kind
constexpr double kTcMid[3] = {25.0, -5.0, -35.0};  // front, middle, hind
constexpr double kTcHalf = 25.0, kCtrMid = 45.0, kCtrHalf = 15.0, kFtiMid = -110.0,
                 kFtiHalf = 5.0;
constexpr int kSwingOrder[6] = {2, 1, 0, 5, 4, 3};  // R3 first, then R2, R1, L3, L2, L1

double rad(double deg) {
  return deg * M_PI / 180.0;
}

class RearUpWave : public amosclimb::sdk::Controller {
 public:
  // the parameters in the order AMOSCLIMB_PLUGIN declares them below
  void reset(std::uint64_t, const Context& c) override {
    period_ = c.params[0];
    rear_ = rad(c.params[1]);
    threshold_ = c.params[2];
    hold_ = c.params[3];
    down_ = rad(c.params[4]);
    down_s_ = c.params[5];
    edge_lift_ = c.params[6];
    dt_ = 1.0 / c.control_rate_hz;
    lower_ = c.joint_lower;
    upper_ = c.joint_upper;
    steps_ = 0;
    last_echo_ = -1e9;
    backbone_ = 0.0;
  }

  Targets step(const Frame& f) override {
    const double t = steps_++ * dt_;
    if (std::max(f.ultrasonic[0], f.ultrasonic[1]) > threshold_) last_echo_ = t;
    // rear up while the obstacle is ahead, then bend down to bring the rear up
    const double since = t - last_echo_;
    const double goal = since < hold_ ? rear_ : since < hold_ + down_s_ ? -down_ : 0.0;
    backbone_ += 0.1 * (goal - backbone_);
    Targets out{};
    for (int leg = 0; leg < 6; ++leg) set_leg(leg, t, f.infrared[leg], out);
    out[kBackbone] = backbone_;
    // keep every target inside the joint limits the context gives
    for (int j = 0; j < amosclimb::sdk::kJoints; ++j)
      out[j] = std::clamp(out[j], lower_[j], upper_[j]);
    return out;
  }

  std::vector<std::string> signal_names() const override { return {"backbone_goal"}; }
  void signal_values(std::vector<double>& v) const override { v.push_back(backbone_); }

 private:
  void set_leg(int leg, double t, double ir, Targets& out) const {
    const double share = 1.0 / 6.0;
    const double phase = std::fmod(t / period_ + kSwingOrder[leg] / 6.0, 1.0);
    double tc, ctr, fti;
    if (phase < share) {  // swing: lift and bring the coxa forward
      const double u = phase / share;
      tc = -std::cos(M_PI * u);
      // an edge in front of the leg (infrared): lift higher, up to the CTr limit
      const double lift = std::sin(M_PI * u) * (ir > 0.0 ? edge_lift_ : 1.0);
      ctr = -1.0 + 2.0 * lift;
      fti = -1.0 + 2.0 * std::min(lift, 1.0);
    } else {  // stance: push the coxa back
      const double u = (phase - share) / (1.0 - share);
      tc = 1.0 - 2.0 * u;
      ctr = fti = -1.0;
    }
    out[leg * 3 + 0] = rad(kTcMid[leg % 3] + kTcHalf * tc);
    out[leg * 3 + 1] = rad(kCtrMid + kCtrHalf * ctr);
    out[leg * 3 + 2] = rad(kFtiMid + kFtiHalf * fti);
  }

  double period_ = 4.4, rear_ = 0, threshold_ = 0.1, hold_ = 6, down_ = 0, down_s_ = 60;
  double edge_lift_ = 1.5;
  double dt_ = 0.05, last_echo_ = -1e9, backbone_ = 0;
  long steps_ = 0;
  std::array<double, amosclimb::sdk::kJoints> lower_{}, upper_{};
};

}  // namespace

// name, then controller.params: {name, default, min, max, unit, meaning}
AMOSCLIMB_PLUGIN(RearUpWave, "rear_up_wave",
                 {{"period_s", 4.4, 0.5, 60.0, "s", "gait cycle"},
                  {"rear_deg", 25.0, 0.0, 45.0, "deg", "backbone lift while an obstacle is ahead"},
                  {"us_threshold", 0.1, 0.0, 1.0, "-", "ultrasonic reading that is an obstacle"},
                  {"hold_s", 6.0, 0.0, 60.0, "s", "backbone up this long after the echo ends"},
                  {"down_deg", 35.0, 0.0, 45.0, "deg", "backbone bend down after that"},
                  {"down_s", 60.0, 0.0, 120.0, "s", "how long it stays bent down"},
                  {"edge_lift", 1.5, 1.0, 1.5, "-", "swing lift when the infrared sees an edge"}})
