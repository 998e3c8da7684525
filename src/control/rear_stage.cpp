#include "amosclimb/control/rear_stage.hpp"

#include <algorithm>
#include <cmath>

#include "amosclimb/core/error.hpp"
#include "param_table.hpp"

namespace amosclimb {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool is_hind(int leg) {
  return leg == kR3 || leg == kL3;
}
bool is_middle(int leg) {
  return leg == kR2 || leg == kL2;
}

const std::vector<ParamRow<RearStageConfig>>& rear_stage_rows() {
  using C = RearStageConfig;
  const C d;
  static const std::vector<ParamRow<C>> rows = {
      {{"hind_legs", 1.0, 0.0, 1.0, "-",
        "1 adjusts the hind and middle legs in the rear stage, 0 off"},
       nullptr,
       &C::enabled},
      {{"rear_reared_bj_deg", d.reared_bj_deg, 0.0, 45.0, "deg",
        "backbone angle (joint sensor) that counts as reared"},
       &C::reared_bj_deg},
      {{"rear_memory_s", d.memory_s, 1.0, 600.0, "s",
        "a rear stage can start this long after the backbone was last reared"},
       &C::memory_s},
      {{"rear_hold_s", d.hold_s, 0.0, 60.0, "s",
        "the stage stays on this long after its condition last held"},
       &C::hold_s},
      {{"hind_ctr_deg", d.hind_ctr_deg, -90.0, 90.0, "deg",
        "hind CTr target added in stance during the stage (- down: depression)"},
       &C::hind_ctr_deg},
      {{"hind_fti_deg", d.hind_fti_deg, -90.0, 90.0, "deg",
        "hind FTi target added in stance during the stage (+ up: extension)"},
       &C::hind_fti_deg},
      {{"hind_tc_deg", d.hind_tc_deg, -60.0, 60.0, "deg",
        "hind TC target added during the stage (- backward)"},
       &C::hind_tc_deg},
      {{"middle_tc_deg", d.middle_tc_deg, -60.0, 60.0, "deg",
        "middle TC target added during the stage (+ forward: reach onto the top)"},
       &C::middle_tc_deg},
  };
  return rows;
}

}  // namespace

std::vector<sdk::ParamSpec> rear_stage_params() {
  return param_specs(rear_stage_rows());
}

RearStageConfig rear_stage_config(const std::vector<double>& p) {
  return read_params(rear_stage_rows(), p, "rear stage");
}

RearStageDetector::RearStageDetector(const RearStageConfig& c, double control_rate_hz)
    : config_(c), dt_(1.0 / control_rate_hz) {}

double RearStageDetector::step(const sdk::Frame& s) {
  const RearStageConfig& k = config_;
  // climbing memory: set while the backbone (its joint sensor) is reared, then runs down
  const bool reared_now = s.joint_angle[kBackbone] > k.reared_bj_deg * kDeg;
  reared_ = reared_now ? 1.0 : std::max(0.0, reared_ - dt_ / k.memory_s);
  // a front foot has had a foothold lately (the front is up, or walking)
  const bool front_touch = s.foot_contact[kR1] < 0 || s.foot_contact[kL1] < 0;
  front_recent_ = front_touch ? 1.0 : std::max(0.0, front_recent_ - dt_ / k.front_recent_s);
  // pair memories as the backbone control keeps them: both legs of a pair off the ground for a
  // while, which walking never does (the legs of a pair swing at different times)
  const double a = k.contact_lowpass;
  middle_ = a * middle_ +
            (1 - a) * std::min(no_contact(s.foot_contact[kR2]), no_contact(s.foot_contact[kL2]));
  hind_ = a * hind_ +
          (1 - a) * std::min(no_contact(s.foot_contact[kR3]), no_contact(s.foot_contact[kL3]));
  const bool rear_off = middle_ > k.lost_threshold || hind_ > k.lost_threshold;
  // the stage: reared lately, the front up, the rear not; held across short contacts
  const bool condition = reared_ > 0 && front_recent_ > 0 && rear_off;
  hold_ = condition ? k.hold_s : std::max(0.0, hold_ - dt_);
  active_ = condition || hold_ > 0;
  const double rate = k.rise_s > 0 ? dt_ / k.rise_s : 1.0;
  output_ = std::clamp(output_ + (active_ ? rate : -rate), 0.0, 1.0);
  return output_;
}

void adjust_rear_legs(sdk::Targets& t, double stage, const std::array<bool, kLegs>& swing,
                      const RearStageConfig& c) {
  if (!c.enabled || stage <= 0) return;
  for (int leg = 0; leg < kLegs; ++leg) {
    if (is_hind(leg)) {
      t[joint_id(leg, kTC)] += stage * c.hind_tc_deg * kDeg;
      if (!swing[leg]) {
        t[joint_id(leg, kCTr)] += stage * c.hind_ctr_deg * kDeg;
        t[joint_id(leg, kFTi)] += stage * c.hind_fti_deg * kDeg;
      }
    } else if (is_middle(leg)) {
      t[joint_id(leg, kTC)] += stage * c.middle_tc_deg * kDeg;
    }
  }
}

}  // namespace amosclimb
