#include "observer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/results.hpp"
#include "amosclimb/world/servo.hpp"

namespace amosclimb {
namespace {

constexpr double kRad2Deg = 180.0 / M_PI;
constexpr double kSettle = 2.0;       // [s] before standing metrics count
constexpr double kTouchForce = 0.05;  // [N] a foot force that counts as touching
constexpr double kLoadedForce = 2.0;  // [N] a foot force whose friction use is counted
constexpr double kFrictionBin = 0.01;
constexpr int kFrictionBins = 300;  // ratios 0 .. 3

const char* leg_role(int leg) {
  static const char* roles[] = {"front", "middle", "hind"};
  return roles[leg % 3];
}

std::string foot_label(int leg) {
  return std::string(leg_role(leg)) + " foot " + leg_name(leg);
}

std::string cm(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", 100.0 * m);
  return text;
}

// where a stance that is not on the top was
std::string stance_place(const Vec3& p, const StepObstacle& s, double tol) {
  if (p.z() < tol) return "on the lower ground";
  if (p.x() <= s.distance) return "on the step face";
  if (p.x() >= s.distance + s.depth) return "beyond the far edge";
  return cm(s.height - p.z()) + " below the top";
}

double yaw_of(const Pose& p) {
  const Vec3 x = p.rotation * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

}  // namespace

std::string climb_missing_now(const ClimbView& v, const StepObstacle& s, const OutcomeConfig& o) {
  if (!v.trunk_missing.empty()) return v.trunk_missing;
  for (int leg = 0; leg < kLegs; ++leg) {
    const FootView& f = v.feet[leg];
    if (!f.has_stance) return foot_label(leg) + " has not touched anything";
    if (f.touches_ground) return foot_label(leg) + " touches the lower ground";
    const Vec3& p = f.stance;
    const bool over = p.x() > s.distance && p.x() < s.distance + s.depth;
    if (!over || std::abs(p.z() - s.height) > o.foot_height_tolerance_m) {
      return foot_label(leg) + " last stance " + stance_place(p, s, o.foot_height_tolerance_m);
    }
  }
  return "";
}

std::string goal_missing_now(const ClimbView& v, const GoalConfig& goal,
                             const TerrainGeometry& terrain, const OutcomeConfig& o) {
  if (!v.trunk_missing.empty()) return v.trunk_missing;
  for (int leg = 0; leg < kLegs; ++leg) {
    const FootView& f = v.feet[leg];
    if (!f.has_stance) return foot_label(leg) + " has not touched anything";
    const Vec3& p = f.stance;
    if (p.x() <= goal.x_min) return foot_label(leg) + " last stance before the goal";
    const double off = p.z() - terrain_height(terrain, p.x(), p.y());
    if (std::abs(off) > o.foot_height_tolerance_m)
      return foot_label(leg) + " last stance " + cm(std::abs(off)) +
             (off > 0 ? " above" : " below") + " the terrain";
  }
  return "";
}

std::string weight_missing(double mean_fraction, const OutcomeConfig& o) {
  if (mean_fraction >= o.weight_fraction) return "";
  return "feet carried " + std::to_string(static_cast<int>(std::floor(100.0 * mean_fraction))) +
         " % of the weight";
}

TrialObserver::TrialObserver(const RobotModel& model, const Scenario& scenario, const World& world)
    : model_(model), scenario_(scenario), terrain_{world.obstacles(), world.heightfields()} {
  rear_ = model.link_index("trunk_rear");
  front_ = model.link_index("trunk_front");
  bj_ = model.joint_index("BJ");
  if (rear_ < 0 || front_ < 0 || bj_ < 0) {
    throw Error(
        located(model.source, 0, "the model needs links trunk_rear, trunk_front and joint BJ"));
  }
  for (int trunk : {rear_, front_}) {
    const auto& shapes = model.links[trunk].shapes;
    if (shapes.empty() || shapes.front().type != ShapeType::kBox)
      throw Error(located(
          model.source, 0,
          "link '" + model.links[trunk].name + "' needs a box collision shape (its first)"));
  }
  for (int leg = 0; leg < kLegs; ++leg) {
    const int tib = model.link_index(std::string(leg_name(leg)) + "_tibia");
    if (tib < 0) throw Error(located(model.source, 0, "the model needs the tibia links"));
    tibias_.push_back(tib);
    foot_shapes_.emplace_back();
    foot_radius_.push_back(0.0);
    for (const auto& s : model.links[tib].shapes) {
      if (s.type != ShapeType::kSphere) continue;
      foot_shapes_.back() = s.name;
      foot_radius_.back() = s.radius;
    }
    if (foot_shapes_.back().empty())
      throw Error(located(
          model.source, 0,
          "link '" + model.links[tib].name + "' needs a sphere collision shape (the foot)"));
  }
  weight_n_ = model.total_mass() * scenario.world.mass_scale * scenario.world.gravity.norm();
  const long hold_steps = std::max(1L, std::lround(scenario.outcome.settle_s / scenario.world.dt));
  weight_share_.assign(static_cast<size_t>(hold_steps), 0.0);
  friction_bins_.assign(kFrictionBins, 0);
  const Pose p = world.link_pose(rear_);
  start_pos_ = p.position;
  start_yaw_ = yaw_of(p);
  start_com_z_ = world.robot_com().z();
  max_com_z_ = start_com_z_;
  window_start_x_ = start_pos_.x();
  for (size_t j = 0; j < model.joints.size(); ++j)
    prev_angle_.push_back(world.joint_angle(static_cast<int>(j)));
}

double TrialObserver::pitch_deg(const World& world) const {
  const Vec3 x = world.link_pose(rear_).rotation * Vec3::UnitX();
  return std::asin(std::clamp(x.z(), -1.0, 1.0)) * kRad2Deg;
}

// body-substrate angle: the torso axis from the rear segment's tail to the front segment's nose
double TrialObserver::body_angle_deg(const World& world) const {
  const Pose rear = world.link_pose(rear_), front = world.link_pose(front_);
  const auto& rs = model_.links[rear_].shapes.front();
  const auto& fs = model_.links[front_].shapes.front();
  const Vec3 tail = rear.apply(rs.origin.apply(Vec3(-0.5 * rs.size.x(), 0, 0)));
  const Vec3 nose = front.apply(fs.origin.apply(Vec3(0.5 * fs.size.x(), 0, 0)));
  const Vec3 d = nose - tail;
  return std::atan2(d.z(), std::hypot(d.x(), d.y())) * kRad2Deg;
}

double TrialObserver::roll_deg(const World& world) const {
  const Vec3 y = world.link_pose(rear_).rotation * Vec3::UnitY();
  return std::asin(std::clamp(y.z(), -1.0, 1.0)) * kRad2Deg;
}

void TrialObserver::on_control(const World& world, const SensorFrame& f) {
  if (world.time() < kSettle) return;
  ++control_steps_;
  bool all = true;
  for (double fc : f.fc) all = all && fc < 0;
  if (all) ++all_contact_steps_;
}

void TrialObserver::on_step(const World& world) {
  const double t = world.time();
  observe_torques(world);
  observe_feet(world);
  for (int tib : tibias_)
    r_.max_foot_sink_m = std::max(r_.max_foot_sink_m, -world.sphere_clearance(tib));
  if ((world.link_contacts(rear_) | world.link_contacts(front_)) & kTouchGround) {
    if (!scenario_.step) r_.trunk_touched_ground = true;
  }
  const double z = world.link_pose(rear_).position.z();
  if (t >= kSettle) {
    min_z_ = std::min(min_z_, z);
    max_z_ = std::max(max_z_, z);
  }
  r_.max_pitch_deg = std::max(r_.max_pitch_deg, pitch_deg(world));
  r_.max_body_angle_deg = std::max(r_.max_body_angle_deg, body_angle_deg(world));
  r_.max_backbone_deg = std::max(r_.max_backbone_deg, std::abs(world.joint_angle(bj_)) * kRad2Deg);
  max_com_z_ = std::max(max_com_z_, world.robot_com().z());
  check_outcome(world);
}

// a joint whose angle was beyond its range when the step began leaned on its mechanical
// stop: that torque is the stop's, not the servo's (whose motor ode caps at the effort)
void TrialObserver::observe_torques(const World& world) {
  for (int j = 0; j < static_cast<int>(model_.joints.size()); ++j) {
    const Joint& jt = model_.joints[j];
    const double torque = world.joint_torque(j);
    const double ratio = std::abs(torque) / stall_torque(jt, scenario_.servo);
    const bool on_stop = prev_angle_[j] < jt.lower || prev_angle_[j] > jt.upper;
    if (on_stop) {
      if (ratio > r_.max_stop_torque_ratio) {
        r_.max_stop_torque_ratio = ratio;
        r_.max_stop_torque_joint = jt.name;
      }
    } else {
      const double power = torque * world.joint_rate(j);
      r_.max_joint_power_w = std::max(r_.max_joint_power_w, std::abs(power));
      r_.max_drive_power_w = std::max(r_.max_drive_power_w, power);
      if (ratio > r_.max_torque_ratio) {
        r_.max_torque_ratio = ratio;
        r_.max_torque_joint = jt.name;
      }
    }
    prev_angle_[j] = world.joint_angle(j);
  }
}

namespace {

// the first of `check`'s complaints about a corner of a trunk segment's boxes, or "":
// check(segment name, corner in world coordinates) returns "" for a good corner
template <class Check>
std::string first_corner_missing(const RobotModel& model, const World& world,
                                 std::initializer_list<std::pair<int, const char*>> segments,
                                 Check check) {
  for (const auto& [link, segment] : segments) {
    const Pose p = world.link_pose(link);
    for (const auto& shape : model.links[link].shapes) {
      if (shape.type != ShapeType::kBox) continue;
      const Vec3 half = 0.5 * shape.size;
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(),
                          (c & 4 ? 1 : -1) * half.z());
        std::string missing = check(segment, p.apply(shape.origin.apply(corner)));
        if (!missing.empty()) return missing;
      }
    }
  }
  return "";
}

}  // namespace

// the whole trunk (every corner of both segments) beyond the step's edge and above its top;
// "" when it is, else what is missing
std::string TrialObserver::trunk_missing(const World& world) const {
  const StepObstacle& s = *scenario_.step;
  const std::string corner = first_corner_missing(
      model_, world, {{rear_, "rear"}, {front_, "front"}},
      [&](const char* segment, const Vec3& w) -> std::string {
        if (w.x() <= s.distance || w.x() >= s.distance + s.depth)
          return std::string("the ") + segment + " trunk segment is not wholly over the step";
        if (w.z() < s.height - 0.01)
          return std::string("the ") + segment + " trunk segment is not wholly above the top";
        return "";
      });
  if (!corner.empty()) return corner;
  if (std::abs(pitch_deg(world)) >= 30.0 || std::abs(roll_deg(world)) >= 30.0)
    return "the trunk is tilted by 30 deg or more";
  return "";
}

// every corner of both trunk segments beyond the goal, the trunk not tilted
std::string TrialObserver::goal_trunk_missing(const World& world) const {
  const double x_min = scenario_.outcome.goal->x_min;
  const std::string corner = first_corner_missing(
      model_, world, {{rear_, "rear"}, {front_, "front"}},
      [&](const char* segment, const Vec3& w) -> std::string {
        if (w.x() > x_min) return "";
        return std::string("the ") + segment + " trunk segment is not wholly beyond the goal";
      });
  if (!corner.empty()) return corner;
  if (std::abs(pitch_deg(world)) >= 30.0 || std::abs(roll_deg(world)) >= 30.0)
    return "the trunk is tilted by 30 deg or more";
  return "";
}

// a goal decides when given; otherwise a step's top
bool TrialObserver::has_success_rule() const {
  return scenario_.outcome.goal || scenario_.step;
}

std::string TrialObserver::success_missing_now(const World& world) const {
  if (!scenario_.outcome.goal)
    return climb_missing_now(climb_view(world), *scenario_.step, scenario_.outcome);
  ClimbView v;
  v.trunk_missing = goal_trunk_missing(world);
  v.feet = feet_;
  return goal_missing_now(v, *scenario_.outcome.goal, terrain_, scenario_.outcome);
}

// each foot's latest stance and ground touch, and the feet's share of the weight
void TrialObserver::observe_feet(const World& world) {
  double carried = 0.0;
  for (int leg = 0; leg < kLegs; ++leg) {
    const int tib = tibias_[leg];
    const double force = world.shape_normal_force(tib, foot_shapes_[leg]);
    carried += force;
    if (force > kLoadedForce)
      count_friction(world.shape_tangential_force(tib, foot_shapes_[leg]) / force);
    FootView& f = feet_[leg];
    f.touches_ground = (world.link_contacts(tib) & kTouchGround) != 0;
    if (force <= kTouchForce) continue;
    f.has_stance = true;
    f.stance = foot_centre(world, leg) - Vec3(0, 0, foot_radius_[leg]);
  }
  weight_share_[weight_next_] = weight_n_ > 0 ? carried / weight_n_ : 0.0;
  weight_next_ = (weight_next_ + 1) % weight_share_.size();
  weight_count_ = std::min(weight_count_ + 1, weight_share_.size());
}

void TrialObserver::count_friction(double ratio) {
  r_.foot_friction_max = std::max(r_.foot_friction_max, ratio);
  const int bin = std::clamp(static_cast<int>(ratio / kFrictionBin), 0, kFrictionBins - 1);
  ++friction_bins_[bin];
}

// the 95th percentile of the counted ratios (upper bin edge)
double TrialObserver::friction_p95() const {
  long total = 0;
  for (long n : friction_bins_) total += n;
  long seen = 0;
  for (int b = 0; b < kFrictionBins && total > 0; ++b) {
    seen += friction_bins_[b];
    if (seen >= 0.95 * total) return (b + 1) * kFrictionBin;
  }
  return 0.0;
}

double TrialObserver::mean_weight_share() const {
  if (weight_count_ == 0) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < weight_count_; ++i) sum += weight_share_[i];
  return sum / static_cast<double>(weight_count_);
}

Vec3 TrialObserver::foot_centre(const World& world, int leg) const {
  const int tib = tibias_[leg];
  const Pose t = world.link_pose(tib);
  for (const auto& s : model_.links[tib].shapes) {
    if (s.name == foot_shapes_[leg]) return t.apply(s.origin.position);
  }
  return t.position;
}

ClimbView TrialObserver::climb_view(const World& world) const {
  ClimbView v;
  v.trunk_missing = trunk_missing(world);
  v.feet = feet_;
  return v;
}

// once the trunk has stood above the step's top, dropping back below half its height is a fall
bool TrialObserver::fell_off(const World& world) {
  const StepObstacle& s = *scenario_.step;
  const Vec3 com = world.link_com(rear_);
  const bool over = com.x() > s.distance && com.x() < s.distance + s.depth;
  if (over && com.z() > s.height) was_up_ = true;
  return was_up_ && com.z() < 0.5 * s.height;
}

void TrialObserver::check_outcome(const World& world) {
  const double t = world.time();
  const OutcomeConfig& o = scenario_.outcome;
  if (std::abs(pitch_deg(world)) > o.flip_deg || std::abs(roll_deg(world)) > o.flip_deg) {
    r_.outcome = Outcome::kFell;
    r_.message = "the trunk rolled or pitched over";
    decided_ = true;
    return;
  }
  if (!has_success_rule()) return;
  if (!scenario_.outcome.goal && fell_off(world)) {
    r_.outcome = Outcome::kFell;
    r_.message = "the trunk fell off the step";
    decided_ = true;
    return;
  }
  // strict: trunk and every foot up throughout the hold, the feet carrying the weight
  if (success_missing_now(world).empty()) {
    if (on_top_since_ < 0) on_top_since_ = t;
    if (t - on_top_since_ >= o.settle_s - 1e-9) {
      if (weight_missing(mean_weight_share(), o).empty()) {
        r_.outcome = o.goal ? Outcome::kReached : Outcome::kClimbed;
        r_.time_to_climb_s = on_top_since_;
        decided_ = true;
        return;
      }
      on_top_since_ = t;  // the belly or a shin carried weight: hold again
    }
    return;
  }
  on_top_since_ = -1.0;
  if (t - window_start_t_ >= o.stuck_window_s) {
    const double x = world.link_pose(rear_).position.x();
    if (x - window_start_x_ < o.stuck_progress_m) {
      r_.outcome = Outcome::kStuck;
      r_.message = "no forward progress for " + std::to_string(o.stuck_window_s) + " s";
      decided_ = true;
    }
    window_start_t_ = t;
    window_start_x_ = x;
  }
}

void TrialObserver::numerical_failure(const World& world) {
  r_.outcome = Outcome::kNumericalFailure;
  r_.message = "non-finite or runaway body state at t = " + std::to_string(world.time()) + " s";
  decided_ = true;
}

TrialResult TrialObserver::finish(const World& world) {
  TrialResult r = r_;
  r.sim_time_s = world.time();
  if (!decided_) r.outcome = has_success_rule() ? Outcome::kTimeout : Outcome::kCompleted;
  if (r.outcome == Outcome::kNumericalFailure) return r;
  r.foot_friction_p95 = friction_p95();
  if (has_success_rule() && !is_success(r.outcome)) {
    r.reason = success_missing_now(world);
    if (r.reason.empty()) r.reason = weight_missing(mean_weight_share(), scenario_.outcome);
    if (r.reason.empty())
      r.reason =
          "the hold of " + std::to_string(scenario_.outcome.settle_s) + " s was not complete";
  }
  const Pose p = world.link_pose(rear_);
  const Vec3 d = p.position - start_pos_;
  const Vec3 heading(std::cos(start_yaw_), std::sin(start_yaw_), 0.0);
  r.distance_m = d.dot(heading);
  r.lateral_drift_m = std::abs(d.x() * -heading.y() + d.y() * heading.x());
  r.heading_change_deg = wrap(yaw_of(p) - start_yaw_) * kRad2Deg;
  r.mean_speed_mps = r.sim_time_s > 0 ? r.distance_m / r.sim_time_s : 0.0;
  r.trunk_height_m = p.position.z();
  r.trunk_height_drift_m = max_z_ >= min_z_ ? max_z_ - min_z_ : 0.0;
  r.all_feet_contact_fraction = control_steps_ ? double(all_contact_steps_) / control_steps_ : 0.0;
  r.com_elevation_m = max_com_z_ - start_com_z_;
  r.final_pose = {p.position.x(), p.position.y(), p.position.z(), p.rotation.w(),
                  p.rotation.x(), p.rotation.y(), p.rotation.z()};
  return r;
}

void TrialObserver::state_names(std::vector<std::string>& n) {
  for (const char* k : {"trunk_x", "trunk_y", "trunk_z", "pitch_deg", "roll_deg", "body_angle_deg",
                        "bj_deg", "com_z"}) {
    n.emplace_back(k);
  }
  for (int leg = 0; leg < kLegs; ++leg) {
    n.push_back(std::string("foot_x_") + leg_name(leg));
    n.push_back(std::string("foot_z_") + leg_name(leg));
    n.push_back(std::string("ft_") + leg_name(leg));  // friction force [N]
  }
  // normal and friction force on the shells: each trunk segment, then all legs' [N]
  for (const char* k : {"fn_trunk_rear", "ft_trunk_rear", "fn_trunk_front", "ft_trunk_front",
                        "fn_leg_shells", "ft_leg_shells"}) {
    n.emplace_back(k);
  }
}

void TrialObserver::state_values(const World& world, std::vector<double>& v) const {
  const Pose p = world.link_pose(rear_);
  v.push_back(p.position.x());
  v.push_back(p.position.y());
  v.push_back(p.position.z());
  v.push_back(pitch_deg(world));
  v.push_back(roll_deg(world));
  v.push_back(body_angle_deg(world));
  v.push_back(world.joint_angle(bj_) * kRad2Deg);
  v.push_back(world.robot_com().z());
  for (int leg = 0; leg < kLegs; ++leg) {
    const int tib = tibias_[leg];
    const Pose t = world.link_pose(tib);
    Vec3 foot = t.position;
    for (const auto& s : model_.links[tib].shapes) {
      if (s.type == ShapeType::kSphere) foot = t.apply(s.origin.position);
    }
    v.push_back(foot.x());
    v.push_back(foot.z());
    v.push_back(world.shape_tangential_force(tib, foot_shapes_[leg]));
  }
  ShellForce legs;
  for (int l = 0; l < static_cast<int>(model_.links.size()); ++l) {
    if (l == rear_ || l == front_) continue;
    const ShellForce f = world.shell_forces(l);
    legs.normal += f.normal;
    legs.friction += f.friction;
  }
  for (const ShellForce& f : {world.shell_forces(rear_), world.shell_forces(front_), legs}) {
    v.push_back(f.normal);
    v.push_back(f.friction);
  }
}

}  // namespace amosclimb
