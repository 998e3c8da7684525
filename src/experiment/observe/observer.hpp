#pragma once
// watches a trial's simulated state: metrics and the outcome (never seen by the controller).
#include <array>
#include <string>
#include <vector>

#include "amosclimb/control/signals.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

// one foot as the climb check sees it
struct FootView {
  bool has_stance = false;      // the foot has touched something since the start
  Vec3 stance = Vec3::Zero();   // lowest point of the foot at its latest contact [m]
  bool touches_ground = false;  // the lower leg touches the ground below the step now
};

// the simulated state the strict climb check reads at one instant
struct ClimbView {
  std::string trunk_missing;  // why the trunk is not wholly beyond the edge and above the top
  std::array<FootView, kLegs> feet;
};

// the first condition of a strict climb that is missing now, or "" when none is
std::string climb_missing_now(const ClimbView& v, const StepObstacle& step,
                              const OutcomeConfig& outcome);
// the same for a goal: the trunk (in v.trunk_missing) and every foot's latest stance beyond
// goal.x_min, each stance on the terrain's surface within the foot height tolerance
std::string goal_missing_now(const ClimbView& v, const GoalConfig& goal,
                             const TerrainGeometry& terrain, const OutcomeConfig& outcome);
// the weight condition: the feet's mean share of the robot's weight over the hold
std::string weight_missing(double mean_fraction, const OutcomeConfig& outcome);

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
  std::string trunk_missing(const World& world) const;
  std::string goal_trunk_missing(const World& world) const;
  std::string success_missing_now(const World& world) const;
  bool has_success_rule() const;
  void observe_feet(const World& world);
  double mean_weight_share() const;
  void count_friction(double ratio);
  double friction_p95() const;
  Vec3 foot_centre(const World& world, int leg) const;
  ClimbView climb_view(const World& world) const;
  double pitch_deg(const World& world) const;
  double roll_deg(const World& world) const;
  double body_angle_deg(const World& world) const;

  const RobotModel& model_;
  const Scenario& scenario_;
  TerrainGeometry terrain_;  // what the world holds, for the goal's surface check
  int rear_ = -1, front_ = -1;
  int bj_ = -1;
  std::vector<int> tibias_;
  std::vector<std::string> foot_shapes_;  // the foot sphere of each tibia
  std::vector<double> foot_radius_;
  std::array<FootView, kLegs> feet_;
  std::vector<double> weight_share_;  // ring of the feet's weight share over the settle time
  size_t weight_next_ = 0, weight_count_ = 0;
  double weight_n_ = 0.0;            // the robot's weight [N]
  std::vector<long> friction_bins_;  // histogram of the loaded feet's tangential / normal
  std::vector<double> prev_angle_;   // joint angles when the current step began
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
