#pragma once
// watches a trial's simulated state: metrics and the outcome (never seen by the controller).
#include <vector>

#include "amosclimb/control/signals.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

class TrialObserver {
 public:
  TrialObserver(const RobotModel& model, const Scenario& scenario, const World& world);

  void on_control(const World& world, const SensorFrame& f);
  void on_step(const World& world);
  void numerical_failure(const World& world);
  bool decided() const { return decided_; }
  TrialResult finish(const World& world);

  static void state_names(std::vector<std::string>& names);
  void state_values(const World& world, std::vector<double>& values) const;

 private:
  void check_outcome(const World& world);
  void observe_torques(const World& world);
  bool fell_off(const World& world);
  bool on_top(const World& world) const;
  double pitch_deg(const World& world) const;
  double roll_deg(const World& world) const;
  double body_angle_deg(const World& world) const;

  const RobotModel& model_;
  const Scenario& scenario_;
  int rear_ = -1, front_ = -1;
  int bj_ = -1;
  std::vector<int> tibias_;
  std::vector<double> prev_angle_;  // joint angles when the current step began
  TrialResult r_;
  bool decided_ = false;
  Vec3 start_pos_;
  double start_yaw_ = 0.0;
  double start_com_z_ = 0.0;
  double max_com_z_ = 0.0;
  double min_z_ = 1e9, max_z_ = -1e9;
  long control_steps_ = 0, all_contact_steps_ = 0;
  double on_top_since_ = -1.0;
  bool was_up_ = false;  // the trunk has stood above the step
  double window_start_t_ = 0.0, window_start_x_ = 0.0;
};

}  // namespace amosclimb
