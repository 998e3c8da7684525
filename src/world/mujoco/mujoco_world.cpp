// the mujoco door: the same RobotModel as generated mjcf, the same servo law, contacts mapped
// from the ode materials, rays by mj_ray. README "Two engines" has the mapping.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include "../engine.hpp"
#include "amosclimb/core/error.hpp"
#include "amosclimb/world/body_law.hpp"
#include "amosclimb/world/servo.hpp"

namespace amosclimb {
namespace {

constexpr int kEnvGroup = 1;  // geom group of the ground and obstacles, the only ones rays see

// mujoco's buffers: contacts and constraint rows. the most seen in any scenario is 19 contacts
// and 76 rows (rough ground); mujoco sizes its stack as about 5 rows^2, which at the earlier
// 2000 rows was 164 MB, zeroed for every trial (0.3-0.4 s of a 1 s trial)
constexpr int kMaxContacts = 100;
constexpr int kMaxRows = 500;

[[noreturn]] void mujoco_failure(const char* msg) {
  std::fprintf(stderr, "amosclimb: error: mujoco gave up (%s)\n", msg);
  std::fflush(nullptr);
  std::_Exit(3);
}

void quiet_warning(const char*) {}  // warnings are read from mjData instead

void init_mujoco_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    mju_user_error = &mujoco_failure;
    mju_user_warning = &quiet_warning;
  });
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec_text(const Vec3& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat_text(const Quat& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

std::string pose_attrs(const Pose& p) {
  return " pos=\"" + vec_text(p.position) + "\" quat=\"" + quat_text(p.rotation) + "\"";
}

std::string geom_size(const Shape& s) {
  switch (s.type) {
    case ShapeType::kBox:
      return "type=\"box\" size=\"" + vec_text(0.5 * s.size) + "\"";
    case ShapeType::kCapsule:
      return "type=\"capsule\" size=\"" + num(s.radius) + " " + num(0.5 * s.length) + "\"";
    case ShapeType::kSphere:
      return "type=\"sphere\" size=\"" + num(s.radius) + "\"";
  }
  return "";
}

// mujoco's contact (timeconst, dampratio) from ode's spring and damper per contact point, for the
// mass one foot carries: the same natural frequency and damping ratio
std::string contact_solref(const ContactConfig& c, double foot_mass) {
  const double omega = std::sqrt(c.stiffness / foot_mass);
  const double zeta = c.damping / (2.0 * std::sqrt(c.stiffness * foot_mass));
  return num(1.0 / (omega * zeta)) + " " + num(zeta);
}

// mujoco's elevation scale: the highest sample (positive, as mujoco needs) [m]
double heightfield_top(const Heightfield& f) {
  return std::max(1e-6, *std::max_element(f.heights.begin(), f.heights.end()));
}

struct MjcfBuilder {
  const EngineSetup& s;
  std::ostringstream xml;
  std::vector<std::vector<int>> children;  // joints by parent link

  std::string shape_name(int link, int shape) const {
    return "g" + std::to_string(link) + "_" + std::to_string(shape);
  }

  void body(int link, int depth) {
    const Link& l = s.model.links[link];
    const std::string indent(2 * depth + 4, ' ');
    const Mat3 in = scaled_inertia(l, s.config);
    xml << indent << "<inertial pos=\"" << vec_text(l.com) << "\" mass=\""
        << num(scaled_mass(l, s.config)) << "\" fullinertia=\"" << num(in(0, 0)) << " "
        << num(in(1, 1)) << " " << num(in(2, 2)) << " " << num(in(0, 1)) << " " << num(in(0, 2))
        << " " << num(in(1, 2)) << "\"/>\n";
    for (size_t g = 0; g < l.shapes.size(); ++g) {
      xml << indent << "<geom name=\"" << shape_name(link, static_cast<int>(g)) << "\" "
          << geom_size(l.shapes[g]) << pose_attrs(l.shapes[g].origin) << "/>\n";
    }
    for (int j : children[link]) {
      const Joint& jt = s.model.joints[j];
      const double stall = stall_torque(jt, s.servo);
      xml << indent << "<body name=\"" << s.model.links[jt.child_link].name << "\""
          << pose_attrs(jt.origin) << ">\n";
      // the motor's back-emf line stall / no-load, integrated implicitly by mujoco as damping
      xml << indent << "  <joint name=\"" << jt.name << "\" type=\"hinge\" axis=\""
          << vec_text(jt.axis) << "\" limited=\"true\" range=\"" << num(jt.lower) << " "
          << num(jt.upper) << "\" damping=\"" << num(stall / jt.velocity) << "\"/>\n";
      body(jt.child_link, depth + 1);
      xml << indent << "</body>\n";
    }
  }

  // env0 the ground, then the boxes, then the heightfields
  double env_friction(size_t e) const {
    if (e == 0) return s.config.contact.friction;
    if (e <= s.obstacles.size()) return s.obstacles[e - 1].friction;
    return s.heightfields[e - 1 - s.obstacles.size()].friction;
  }

  // a heightfield's grid: its heights are written into the compiled model (set_heights)
  void heightfield_assets() {
    if (s.heightfields.empty()) return;
    xml << "  <asset>\n";
    for (size_t i = 0; i < s.heightfields.size(); ++i) {
      const Heightfield& f = s.heightfields[i];
      xml << "    <hfield name=\"hf" << i << "\" nrow=\"" << f.ny << "\" ncol=\"" << f.nx
          << "\" size=\"" << num(0.5 * (f.nx - 1) * f.cell_m) << " "
          << num(0.5 * (f.ny - 1) * f.cell_m) << " " << num(heightfield_top(f)) << " 1\"/>\n";
    }
    xml << "  </asset>\n";
  }

  void heightfield_geoms() {
    for (size_t i = 0; i < s.heightfields.size(); ++i) {
      const Heightfield& f = s.heightfields[i];
      const Vec3 centre =
          f.origin + Vec3(0.5 * (f.nx - 1) * f.cell_m, 0.5 * (f.ny - 1) * f.cell_m, 0);
      xml << "    <geom name=\"env" << s.obstacles.size() + 1 + i
          << "\" type=\"hfield\" hfield=\"hf" << i << "\" pos=\"" << vec_text(centre)
          << "\" group=\"" << kEnvGroup << "\"/>\n";
    }
  }

  void contacts(double foot_mass) {
    const ContactConfig& c = s.config.contact;
    const std::string solref = contact_solref(c, foot_mass);
    xml << "  <contact>\n";
    for (size_t l = 0; l < s.model.links.size(); ++l) {
      for (size_t g = 0; g < s.model.links[l].shapes.size(); ++g) {
        const int link = static_cast<int>(l), shape = static_cast<int>(g);
        const bool foot = s.layout.is_foot(link, shape);
        for (size_t e = 0; e <= s.obstacles.size() + s.heightfields.size(); ++e) {
          const double mu = shape_friction(foot, env_friction(e), c);
          xml << "    <pair geom1=\"" << shape_name(link, shape) << "\" geom2=\"env" << e
              << "\" condim=\"3\" friction=\"" << num(mu) << " " << num(mu) << " 0 0 0\" solref=\""
              << solref << "\"/>\n";
        }
      }
    }
    xml << "  </contact>\n";
  }

  std::string build(double dt) {
    children.assign(s.model.links.size(), {});
    for (size_t j = 0; j < s.model.joints.size(); ++j)
      children[s.model.joints[j].parent_link].push_back(static_cast<int>(j));
    const Vec3& g = s.config.gravity;
    xml << "<mujoco model=\"" << s.model.name << "\">\n"
        << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
        << "  <option timestep=\"" << num(dt) << "\" gravity=\"" << vec_text(g)
        << "\" integrator=\"Euler\" cone=\"" << to_string(s.config.contact.cone)
        << "\" noslip_iterations=\"" << s.config.contact.noslip_iterations << "\"/>\n"
        << "  <size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxRows << "\"/>\n"
        << "  <default><geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/></default>\n";
    heightfield_assets();
    xml << "  <worldbody>\n"
        << "    <geom name=\"env0\" type=\"plane\" size=\"0 0 1\" group=\"" << kEnvGroup
        << "\"/>\n";
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
      const BoxObstacle& o = s.obstacles[i];
      xml << "    <geom name=\"env" << i + 1 << "\" type=\"box\" size=\"" << vec_text(0.5 * o.size)
          << "\" pos=\"" << vec_text(o.center) << "\" quat=\"" << quat_text(o.rotation)
          << "\" group=\"" << kEnvGroup << "\"/>\n";
    }
    heightfield_geoms();
    xml << "    <body name=\"" << s.model.links[0].name << "\">\n      <freejoint/>\n";
    body(0, 1);
    xml << "    </body>\n  </worldbody>\n";
    contacts(scaled_total_mass(s.model, s.config) / 6.0);
    xml << "</mujoco>\n";
    return xml.str();
  }
};

}  // namespace

bool mujoco_available() {
  return true;
}

class MujocoWorld final : public WorldEngine {
 public:
  explicit MujocoWorld(const EngineSetup& s)
      : model_(s.model), layout_(s.layout), config_(s.config), servo_(s.servo) {
    init_mujoco_once();
    if (servo_.model != ServoModel::kTorqueSpeed)
      throw Error("servo.model " + std::string(to_string(servo_.model)) +
                  ": mujoco has only the torque_speed servo (use world.engine ode)");
    substeps_ =
        std::max(1, static_cast<int>(std::ceil(config_.dt / config_.mujoco_substep - 1e-9)));
    load(MjcfBuilder{s, {}, {}}.build(config_.dt / substeps_));
    set_body_springs();
    set_heights(s.heightfields);
    place(s.base, s.angles);
    targets_.assign(model_.joints.size(), 0.0);
    for (size_t j = 0; j < s.angles.size() && j < targets_.size(); ++j) targets_[j] = s.angles[j];
    force_.assign(model_.links.size(), {});
    tangential_.assign(model_.links.size(), {});
    for (size_t l = 0; l < model_.links.size(); ++l) {
      force_[l].assign(model_.links[l].shapes.size(), 0.0);
      tangential_[l].assign(model_.links[l].shapes.size(), 0.0);
    }
    flags_.assign(model_.links.size(), 0u);
    torque_.assign(model_.joints.size(), 0.0);
    command_.assign(model_.joints.size(), 0.0);
    bound_.assign(model_.joints.size(), 0.0);
    mode_.assign(model_.joints.size(), 0);
    switches_.assign(model_.joints.size(), 0);
    limit_.assign(model_.joints.size(), 0.0);
    over_.assign(model_.joints.size(), {-1.0, 0.0});
    under_.assign(model_.joints.size(), {-1.0, 0.0});
  }

  ~MujocoWorld() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }

  void set_targets(const std::vector<double>& t) override { targets_ = t; }

  StepStatus step() override {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    clear_readings();
    for (int k = 0; k < substeps_; ++k) {
      servo_substep();
      accumulate_readings(1.0 / substeps_);
    }
    solver_s_ += std::chrono::duration<double>(clock::now() - t0).count();
    time_s_ += config_.dt;
    return healthy() ? StepStatus::kOk : StepStatus::kNumericalFailure;
  }

  double time() const override { return time_s_; }
  double total_mass() const override {
    double sum = 0.0;
    for (int b = 1; b < m_->nbody; ++b) sum += m_->body_mass[b];
    return sum;
  }
  std::pair<double, double> joint_range(int joint) const override {
    return {m_->jnt_range[2 * joint_[joint]], m_->jnt_range[2 * joint_[joint] + 1]};
  }
  double collision_seconds() const override { return 0.0; }  // inside mj_step
  double solver_seconds() const override { return solver_s_; }
  double joint_angle(int j) const override { return d_->qpos[qpos_[j]]; }
  double joint_rate(int j) const override { return d_->qvel[dof_[j]]; }
  double joint_torque(int j) const override { return torque_[j]; }

  Pose link_pose(int link) const override {
    const mjtNum* p = d_->xpos + 3 * body_[link];
    const mjtNum* q = d_->xquat + 4 * body_[link];
    return Pose{Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3])};
  }
  Vec3 link_com(int link) const override {
    const mjtNum* p = d_->xipos + 3 * body_[link];
    return Vec3(p[0], p[1], p[2]);
  }
  Vec3 link_velocity(int link) const override {
    mjtNum v[6];
    mj_objectVelocity(m_, d_, mjOBJ_BODY, body_[link], v, 0);
    return Vec3(v[3], v[4], v[5]);
  }
  double shape_normal_force(int link, int shape) const override { return force_[link][shape]; }
  double shape_tangential_force(int link, int shape) const override {
    return tangential_[link][shape];
  }
  unsigned link_contacts(int link) const override { return flags_[link]; }

  double cast_ray(const Vec3& origin, const Vec3& direction, double max_range) const override {
    const Vec3 dir = direction.normalized();
    const mjtNum pnt[3] = {origin.x(), origin.y(), origin.z()};
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    mjtByte groups[mjNGROUP] = {0};
    groups[kEnvGroup] = 1;
    int geom = -1;
    const double d = mj_ray(m_, d_, pnt, vec, groups, 1, -1, &geom);
    return d >= 0 && d <= max_range ? d : -1.0;
  }

 private:
  // spring_mass body(_shells): each pair's solref in mujoco's direct form (-k', -c'), whose
  // spring is k' times the contact's effective mass; that mass is mujoco's own (the robot
  // body's translational invweight0, the world's is 0), so the pair is ode's k N/m and c N s/m.
  // the damping is capped at 1 / substep, past which an explicit damper overshoots
  void set_body_springs() {
    const SpringMass mode = config_.contact.spring_mass;
    if (mode == SpringMass::kFootShare) return;
    for (int p = 0; p < m_->npair; ++p) {
      const int g = geom_link_[m_->pair_geom1[p]] >= 0 ? m_->pair_geom1[p] : m_->pair_geom2[p];
      if (mode == SpringMass::kBodyShells && layout_.is_foot(geom_link_[g], geom_shape_[g]))
        continue;
      const double inv_mass = m_->body_invweight0[2 * m_->geom_bodyid[g]];
      m_->pair_solref[mjNREF * p] = -config_.contact.stiffness * inv_mass;
      m_->pair_solref[mjNREF * p + 1] =
          -std::min(config_.contact.damping * inv_mass, 1.0 / m_->opt.timestep);
    }
  }

  // mujoco's rows run along +y like ours; its samples are fractions of the elevation scale
  void set_heights(const std::vector<Heightfield>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
      const Heightfield& f = fields[i];
      const double top = heightfield_top(f);
      float* data = m_->hfield_data + m_->hfield_adr[i];
      for (size_t k = 0; k < f.heights.size(); ++k)
        data[k] = static_cast<float>(f.heights[k] / top);
    }
  }

  void load(const std::string& xml) {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    const char* name = "amosclimb.xml";
    mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size()));
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], xml.data(), xml.size());
    char error[1000] = "";
    m_ = mj_loadXML(name, &vfs, error, sizeof error);
    mj_deleteVFS(&vfs);
    if (!m_)
      throw Error(located(model_.source, 0, std::string("mujoco refused the model: ") + error));
    d_ = mj_makeData(m_);
    saved_qpos_.resize(static_cast<size_t>(m_->nq));
    saved_qvel_.resize(static_cast<size_t>(m_->nv));
    saved_warm_.resize(static_cast<size_t>(m_->nv));
    for (const Link& l : model_.links) body_.push_back(mj_name2id(m_, mjOBJ_BODY, l.name.c_str()));
    for (const Joint& j : model_.joints) {
      const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
      joint_.push_back(id);
      line_.push_back(m_->dof_damping[m_->jnt_dofadr[id]]);
      qpos_.push_back(m_->jnt_qposadr[id]);
      dof_.push_back(m_->jnt_dofadr[id]);
    }
    geom_link_.assign(static_cast<size_t>(m_->ngeom), -1);
    geom_shape_.assign(static_cast<size_t>(m_->ngeom), -1);
    for (size_t l = 0; l < model_.links.size(); ++l) {
      for (size_t g = 0; g < model_.links[l].shapes.size(); ++g) {
        const std::string n = "g" + std::to_string(l) + "_" + std::to_string(g);
        const int id = mj_name2id(m_, mjOBJ_GEOM, n.c_str());
        geom_link_[id] = static_cast<int>(l);
        geom_shape_[id] = static_cast<int>(g);
      }
    }
    ground_ = mj_name2id(m_, mjOBJ_GEOM, "env0");
  }

  void place(const Pose& base, const std::vector<double>& angles) {
    const Pose root = base * model_.link_poses({})[0];
    for (int i = 0; i < 3; ++i) d_->qpos[i] = root.position[i];
    d_->qpos[3] = root.rotation.w();
    d_->qpos[4] = root.rotation.x();
    d_->qpos[5] = root.rotation.y();
    d_->qpos[6] = root.rotation.z();
    for (size_t j = 0; j < angles.size() && j < qpos_.size(); ++j) d_->qpos[qpos_[j]] = angles[j];
    mj_forward(m_, d_);
  }

  // the ode servo's soft motor row, torque = b (v - omega_next) within +-max (b = stall /
  // no-load), solved as ode's lcp solves it: each motor is either on its line (b as the joint's
  // damping, which mujoco's euler step makes implicit, and b v applied) or at its bound (a
  // torque source); a substep whose outcome contradicts a motor's mode is redone with it switched
  void servo_substep() {
    plan_servos();
    save_state();
    for (int pass = 0;; ++pass) {
      for (size_t j = 0; j < joint_.size(); ++j) apply_mode(j);
      mj_step(m_, d_);
      if (pass == kMaxPasses || !switch_contradicted_modes()) break;
      restore_state();
    }
    if (!settle_below_the_line()) return;
    restore_state();
    for (size_t j = 0; j < joint_.size(); ++j) apply_mode(j);
    mj_step(m_, d_);
  }

  static constexpr int kMaxPasses = 8;

  void plan_servos() {
    for (size_t j = 0; j < joint_.size(); ++j) {
      const double angle = d_->qpos[qpos_[j]], omega = d_->qvel[dof_[j]];
      const MotorSetting ms =
          servo_motor(targets_[j], angle, model_.joints[j], servo_, m_->opt.timestep);
      command_[j] = ms.velocity;
      bound_[j] = limit_[j] = ms.max_torque;
      const double drive = line_[j] * (ms.velocity - omega);
      mode_[j] = std::abs(drive) <= bound_[j] ? 0 : (drive > 0 ? 1 : -1);
      switches_[j] = 0;
      over_[j] = {-1.0, 0.0};
      under_[j] = {-1.0, 0.0};
    }
  }

  void apply_mode(size_t j) {
    const int dof = dof_[j];
    m_->dof_damping[dof] = mode_[j] == 0 ? line_[j] : 0.0;
    d_->qfrc_applied[dof] = mode_[j] == 0 ? line_[j] * command_[j] : mode_[j] * bound_[j];
  }

  // after a pass, a motor whose outcome contradicts its mode switches: on its line but past
  // its bound -> at the bound in that direction; at its bound where the line asks for less ->
  // on the line. coupled through the contacts, a motor can cycle between the two; from its
  // third switch on it stays a torque source and its torque is solved for the kink where it
  // equals what its line asks (settle)
  bool switch_contradicted_modes() {
    bool changed = false;
    for (size_t j = 0; j < joint_.size(); ++j) {
      const double on_line = line_[j] * (command_[j] - d_->qvel[dof_[j]]);
      if (mode_[j] == 0) {
        if (std::abs(on_line) <= bound_[j] * (1 + 1e-9)) continue;
        mode_[j] = on_line > 0 ? 1 : -1;
      } else if (switches_[j] < 2) {
        if (on_line * mode_[j] >= bound_[j] * (1 - 1e-9)) continue;
        mode_[j] = 0;
      } else if (!settle(j, on_line * mode_[j])) {
        continue;
      }
      ++switches_[j];
      changed = true;
    }
    return changed;
  }

  // a settling motor applied bound_ and its line asked `asked` (both along its mode): the
  // excess bound_ - asked rises with the torque, so torques over and under the line bracket
  // the kink, and a secant between them finds it (one step if the substep is linear in it);
  // at the limit and asked for more is consistent too. false when nothing is to change
  bool settle(size_t j, double asked) {
    const double tau = bound_[j], excess = tau - asked, tol = kSettleTolerance * limit_[j];
    if (std::abs(excess) <= tol || (excess < 0 && tau >= limit_[j] * (1 - 1e-9))) return false;
    (excess > 0 ? over_[j] : under_[j]) = {tau, excess};
    const auto [hi, g_hi] = over_[j];
    const auto [lo, g_lo] = under_[j];
    if (hi >= 0 && lo >= 0) {
      bound_[j] = lo - g_lo * (hi - lo) / (g_hi - g_lo);
    } else {
      bound_[j] = std::clamp(asked, 0.0, limit_[j]);
    }
    return true;
  }

  // passes used up with a settling motor still over its line: step once more at the highest
  // torque found under it, so no motor ends past its line. true if that step is needed
  bool settle_below_the_line() {
    bool needed = false;
    for (size_t j = 0; j < joint_.size(); ++j) {
      if (mode_[j] == 0 || switches_[j] < 3 || under_[j].first < 0) continue;
      const double asked = line_[j] * (command_[j] - d_->qvel[dof_[j]]) * mode_[j];
      if (bound_[j] - asked <= kSettleTolerance * limit_[j]) continue;
      bound_[j] = under_[j].first;
      needed = true;
    }
    return needed;
  }

  static constexpr double kSettleTolerance = 1e-4;  // of the motor's bound [-]

  void save_state() {
    saved_time_ = d_->time;
    std::copy(d_->qpos, d_->qpos + m_->nq, saved_qpos_.begin());
    std::copy(d_->qvel, d_->qvel + m_->nv, saved_qvel_.begin());
    std::copy(d_->qacc_warmstart, d_->qacc_warmstart + m_->nv, saved_warm_.begin());
  }

  void restore_state() {
    d_->time = saved_time_;
    std::copy(saved_qpos_.begin(), saved_qpos_.end(), d_->qpos);
    std::copy(saved_qvel_.begin(), saved_qvel_.end(), d_->qvel);
    std::copy(saved_warm_.begin(), saved_warm_.end(), d_->qacc_warmstart);
  }

  void clear_readings() {
    for (auto& f : force_) std::fill(f.begin(), f.end(), 0.0);
    for (auto& f : tangential_) std::fill(f.begin(), f.end(), 0.0);
    std::fill(flags_.begin(), flags_.end(), 0u);
    std::fill(torque_.begin(), torque_.end(), 0.0);
  }

  // after a substep: the joint torques of the last substep (motor, with the implicit damping at
  // the new speed, plus the joint-limit force), consistent with the joint rates read after it;
  // the contact forces averaged over the step
  void accumulate_readings(double weight) {
    for (size_t j = 0; j < joint_.size(); ++j) {
      const int dof = dof_[j];
      torque_[j] = d_->qfrc_applied[dof] - m_->dof_damping[dof] * d_->qvel[dof];
    }
    add_limit_forces();
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      const bool robot1 = geom_link_[c.geom1] >= 0;
      const int robot = robot1 ? c.geom1 : c.geom2, env = robot1 ? c.geom2 : c.geom1;
      const int link = geom_link_[robot], shape = geom_shape_[robot];
      if (link < 0) continue;
      flags_[link] |= env == ground_ ? kTouchGround : kTouchObstacle;
      mjtNum f[6];
      mj_contactForce(m_, d_, i, f);
      force_[link][shape] += weight * std::abs(f[0]);
      tangential_[link][shape] += weight * std::hypot(f[1], f[2]);
    }
  }

  void add_limit_forces() {
    const bool sparse = mj_isSparse(m_);
    for (int i = 0; i < d_->nefc; ++i) {
      if (d_->efc_type[i] != mjCNSTR_LIMIT_JOINT) continue;
      for (size_t j = 0; j < joint_.size(); ++j) {
        if (d_->efc_id[i] != joint_[j]) continue;
        const int dof = dof_[j];
        double jac = 0.0;
        if (sparse) {
          for (int k = 0; k < d_->efc_J_rownnz[i]; ++k) {
            const int a = d_->efc_J_rowadr[i] + k;
            if (d_->efc_J_colind[a] == dof) jac = d_->efc_J[a];
          }
        } else {
          jac = d_->efc_J[i * m_->nv + dof];
        }
        torque_[j] += d_->efc_force[i] * jac;
      }
    }
  }

  // a full contact or constraint buffer drops contacts: the trial's physics is no longer whole
  bool healthy() const {
    for (const mjtWarning w :
         {mjWARN_BADQACC, mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL})
      if (d_->warning[w].number > 0) return false;
    for (int i = 0; i < m_->nv; ++i)
      if (!std::isfinite(d_->qvel[i]) || std::abs(d_->qvel[i]) > 1000.0) return false;
    for (int i = 0; i < m_->nq; ++i)
      if (!std::isfinite(d_->qpos[i]) || std::abs(d_->qpos[i]) > 1e4) return false;
    return true;
  }

  const RobotModel& model_;
  const RobotLayout& layout_;
  WorldConfig config_;
  ServoConfig servo_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int substeps_ = 1;
  int ground_ = -1;
  std::vector<int> body_, joint_, qpos_, dof_, geom_link_, geom_shape_;
  std::vector<double> targets_, torque_;
  std::vector<double> line_;             // each motor's stall / no-load [N m s/rad]
  std::vector<double> command_, bound_;  // this substep's velocity [rad/s] and torque bound [N m]
  std::vector<int> mode_;                // 0 on the line, +-1 at the bound
  std::vector<int> switches_;            // mode changes of each motor in this substep
  std::vector<double> limit_;            // this substep's torque bound before settling [N m]
  // a settling motor's torques found over and under its line, with their excess [N m]
  std::vector<std::pair<double, double>> over_, under_;
  std::vector<double> saved_qpos_, saved_qvel_, saved_warm_;
  double saved_time_ = 0.0;
  std::vector<std::vector<double>> force_, tangential_;
  std::vector<unsigned> flags_;
  double time_s_ = 0.0, solver_s_ = 0.0;
};

std::unique_ptr<WorldEngine> make_mujoco_world(const EngineSetup& setup) {
  return std::make_unique<MujocoWorld>(setup);
}

}  // namespace amosclimb
