// reactive climbing control = neural locomotion control + backbone joint control + leg reflexes.
#include <algorithm>

#include "amosclimb/control/controller.hpp"

namespace amosclimb {
namespace {

double no_contact(double fc) {
  return 0.5 * (fc + 1.0);
}  // fc +1/-1 -> 1/0

class ClimbingController : public Controller {
 public:
  explicit ClimbingController(const ControllerConfig& c)
      : config_(c),
        nlc_(c.nlc),
        us_(c.us_preprocessing),
        bjc_(c.bjc),
        reflexes_(make_reflexes(c)) {}

  MotorCommand step(const SensorFrame& s) override {
    const auto& legs = nlc_.step();
    us_.step(s.us[0], s.us[1]);
    BjcInputs bjc_in;
    bjc_in.us = us_.output();
    bjc_in.front_no_contact = std::min(no_contact(s.fc[kR1]), no_contact(s.fc[kL1]));
    bjc_in.middle_no_contact = std::min(no_contact(s.fc[kR2]), no_contact(s.fc[kL2]));
    premotor_.bj = bjc_.step(bjc_in);
    for (int leg = 0; leg < kLegs; ++leg) step_leg(leg, legs[leg], s);
    return map_motors(premotor_, config_.motors);
  }

  void signal_names(std::vector<std::string>& n) const override {
    for (const char* k : {"cpg_o0", "cpg_o1", "pp", "psn_ctr", "psn_fti", "vrn_left", "vrn_right",
                          "us_pre", "bjc_up", "bjc_sd", "bjc_su", "bjc_nd", "bjc_nu", "sigma_bj"}) {
      n.emplace_back(k);
    }
    for (int leg = 0; leg < kLegs; ++leg) {
      const std::string p = leg_name(leg);
      for (const char* k : {"_tc_sig", "_ctr_sig", "_fti_sig", "_swing", "_forward", "_delta",
                            "_delta_star", "_ir_pre", "_sigma_e"}) {
        n.push_back(p + k);
      }
    }
  }

  void signal_values(std::vector<double>& v) const override {
    const auto& b = bjc_.neurons();
    const double head[] = {nlc_.cpg().output(0),
                           nlc_.cpg().output(1),
                           nlc_.pp(),
                           nlc_.psn().ctr,
                           nlc_.psn().fti,
                           nlc_.vrn_left(),
                           nlc_.vrn_right(),
                           us_.output(),
                           b[kUp],
                           b[kSd],
                           b[kSu],
                           b[kNd],
                           b[kNu],
                           bjc_.sigma_bj()};
    v.insert(v.end(), std::begin(head), std::end(head));
    for (int leg = 0; leg < kLegs; ++leg) {
      const LegReflexes& r = reflexes_[leg];
      const double row[] = {premotor_.tc[leg],  premotor_.ctr[leg],
                            premotor_.fti[leg], nlc_.legs()[leg].swing ? 1.0 : 0.0,
                            r.forward_model(),  r.delta(),
                            r.delta_star(),     r.ir_preprocessed(),
                            r.sigma_e()};
      v.insert(v.end(), std::begin(row), std::end(row));
    }
  }

 private:
  static std::vector<LegReflexes> make_reflexes(const ControllerConfig& c) {
    std::vector<LegReflexes> r;
    for (int leg = 0; leg < kLegs; ++leg) {
      r.emplace_back(c.searching, c.elevator, leg == kR1 || leg == kL1);
    }
    return r;
  }

  void step_leg(int leg, const LegPattern& p, const SensorFrame& s) {
    LegReflexInputs in;
    in.ctr_command = p.ctr;
    in.fc = s.fc[leg];
    in.ir = s.ir[leg];
    in.swing = p.swing;
    in.swing_started = p.swing && !was_swing_[leg];
    was_swing_[leg] = p.swing;
    const LegShift shift = reflexes_[leg].step(in);
    // pre-motor neurons: linear sums of the pattern and the reflex shifts
    premotor_.tc[leg] = p.tc;
    premotor_.ctr[leg] = p.ctr + shift.ctr;
    premotor_.fti[leg] = p.fti + shift.fti;
  }

  ControllerConfig config_;
  Locomotion nlc_;
  UsPreprocessing us_;
  BackboneControl bjc_;
  std::vector<LegReflexes> reflexes_;
  std::array<bool, kLegs> was_swing_{};
  PreMotor premotor_;
};

// holds the stance posture: every leg at its stance signals, backbone straight
class StandController : public Controller {
 public:
  explicit StandController(const ControllerConfig& c) : posture_(stance_posture(c.motors)) {}
  MotorCommand step(const SensorFrame&) override { return posture_; }
  void signal_names(std::vector<std::string>&) const override {}
  void signal_values(std::vector<double>&) const override {}

 private:
  MotorCommand posture_;
};

}  // namespace

MotorCommand stance_posture(const MotorMappingConfig& motors) {
  PreMotor p;
  p.ctr.fill(-1.0);
  p.fti.fill(-1.0);
  return map_motors(p, motors);
}

std::unique_ptr<Controller> make_controller(const ControllerConfig& config) {
  if (config.type == ControllerType::kStand) return std::make_unique<StandController>(config);
  return std::make_unique<ClimbingController>(config);
}

}  // namespace amosclimb
