// scenario files: strict yaml into the plain Scenario struct.
#include "scenario_yaml.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/scenario.hpp"
#include "amosclimb/experiment/shipped.hpp"
#include "controller_yaml.hpp"
#include "strict_reader.hpp"
#include "terrain_yaml.hpp"

namespace amosclimb {
namespace {

constexpr double kDeg = M_PI / 180.0;

ContactConfig read_contact(StrictMap m, const ContactConfig& d, Engine engine) {
  ContactConfig c;
  c.friction = m.non_negative("friction", d.friction);
  c.body_friction = m.non_negative("body_friction", d.body_friction);
  c.stiffness = m.positive("stiffness", d.stiffness);
  c.damping = m.non_negative("damping", d.damping);
  c.max_points = m.integer("max_points", d.max_points);
  if (c.max_points < 1 || c.max_points > 8) m.fail("max_points", "must be 1..8");
  const std::string solve = m.choice("friction_solve", to_string(d.solve), {"coulomb", "lcp"});
  c.solve = solve == "lcp" ? FrictionSolve::kLcp : FrictionSolve::kCoulomb;
  c.solve_passes = m.integer("friction_passes", d.solve_passes);
  if (c.solve_passes < 2 || c.solve_passes > 32) m.fail("friction_passes", "must be 2..32");
  // the mujoco keys: ode has no noslip pass (0) and holds the circle by friction_solve
  const bool ode = engine == Engine::kOde;
  c.noslip_iterations = m.integer("noslip_iterations", ode ? 0 : d.noslip_iterations);
  if (c.noslip_iterations < 0 || c.noslip_iterations > 100)
    m.fail("noslip_iterations", "must be 0..100");
  if (ode && c.noslip_iterations > 0) {
    m.fail("noslip_iterations",
           "is a mujoco setting (world.engine: mujoco); ode holds friction with friction_solve");
  }
  const std::string cone = m.choice("cone", to_string(d.cone), {"pyramidal", "elliptic"});
  c.cone = cone == "elliptic" ? FrictionCone::kElliptic : FrictionCone::kPyramidal;
  if (ode && c.cone != FrictionCone::kElliptic) {
    m.fail("cone",
           "is a mujoco setting (world.engine: mujoco); ode's friction is set by friction_solve");
  }
  const std::string spring =
      m.choice("spring_mass", to_string(d.spring_mass), {"foot_share", "body", "body_shells"});
  c.spring_mass = spring == "body"          ? SpringMass::kBody
                  : spring == "body_shells" ? SpringMass::kBodyShells
                                            : SpringMass::kFootShare;
  if (ode && c.spring_mass != SpringMass::kFootShare) {
    m.fail("spring_mass",
           "is a mujoco setting (world.engine: mujoco); ode's spring is per metre already");
  }
  m.finish();
  return c;
}

BoxObstacle read_box(const StrictMap& world, const YAML::Node& n, int index) {
  StrictMap m = world.child(n, "world.obstacles[" + std::to_string(index) + "]");
  BoxObstacle b;
  b.name = m.text("name", "box" + std::to_string(index));
  b.size = m.vec3("size", b.size);
  if (b.size.minCoeff() <= 0) m.fail("size", "must be positive");
  b.center = m.vec3("center", b.center);
  b.rotation = Quat(Eigen::AngleAxisd(m.number("yaw_deg", 0.0) * kDeg, Vec3::UnitZ()));
  b.friction = m.non_negative("friction", b.friction);
  m.finish();
  return b;
}

StepObstacle read_step(StrictMap m) {
  StepObstacle s;
  s.height = m.number("height", s.height);
  if (!(s.height > 0) || s.height > 1.0) m.fail("height", "must be positive, at most 1 m");
  s.distance = m.positive("distance", s.distance);
  s.width = m.positive("width", s.width);
  s.depth = m.positive("depth", s.depth);
  s.friction = m.non_negative("friction", s.friction);
  m.finish();
  return s;
}

void read_world(StrictMap m, Scenario& s) {
  WorldConfig& w = s.world;
  w.engine =
      m.choice("engine", "ode", {"ode", "mujoco"}) == "mujoco" ? Engine::kMujoco : Engine::kOde;
  if (!engine_available(w.engine))
    m.fail("engine", "mujoco: this build has no MuJoCo (install libmujoco-dev and rebuild)");
  w.dt = m.positive("dt", w.dt);
  if (w.dt > 0.02 || w.dt < 1e-4) m.fail("dt", "must be 0.0001..0.02 s");
  if (w.engine == Engine::kOde && m.has("mujoco_substep"))
    m.fail("mujoco_substep", "is a mujoco setting (world.engine: mujoco); ode steps by dt");
  w.mujoco_substep = m.positive("mujoco_substep", w.mujoco_substep);
  if (w.mujoco_substep > 0.02 || w.mujoco_substep < 1e-4)
    m.fail("mujoco_substep", "must be 0.0001..0.02 s");
  w.step = m.choice("step", "worldstep", {"worldstep", "quickstep"}) == "quickstep"
               ? StepMethod::kQuickStep
               : StepMethod::kWorldStep;
  w.quickstep_iterations = m.integer("quickstep_iterations", w.quickstep_iterations);
  if (w.quickstep_iterations < 1) m.fail("quickstep_iterations", "must be at least 1");
  w.gravity = m.vec3("gravity", w.gravity);
  w.erp = m.positive("erp", w.erp);
  w.cfm = m.positive("cfm", w.cfm);
  w.contact = read_contact(m.map("contact"), w.contact, w.engine);
  int i = 0;
  for (const auto& n : m.list("obstacles")) s.obstacles.push_back(read_box(m, n, i++));
  if (m.has("step_obstacle")) s.step = read_step(m.map("step_obstacle"));
  s.terrain = read_terrain(m);
  m.finish();
}

void read_robot(StrictMap m, Scenario& s) {
  const std::string urdf = m.text("urdf", "");
  if (urdf.empty()) m.fail("urdf", "is required");
  const auto base = std::filesystem::path(s.source).parent_path();
  s.robot.urdf =
      std::filesystem::path(urdf).is_absolute() ? urdf : (base / urdf).lexically_normal().string();
  StrictMap start = m.map("start");
  s.robot.x = start.number("x", 0.0);
  s.robot.y = start.number("y", 0.0);
  s.robot.z = start.number("z", -1.0);
  s.robot.yaw = start.number("yaw_deg", 0.0) * kDeg;
  start.finish();
  m.finish();
}

void read_searching(StrictMap m, SearchingConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.error_threshold = m.non_negative("error_threshold", c.error_threshold);
  c.gain = m.non_negative("gain", c.gain);
  c.forward_delay = m.integer("forward_delay", c.forward_delay);
  if (c.forward_delay < 0 || c.forward_delay > 20) m.fail("forward_delay", "must be 0..20");
  c.fti_ratio = m.number("fti_ratio", c.fti_ratio);
  c.max_shift = m.non_negative("max_shift", c.max_shift);
  c.front_scale = m.non_negative("front_scale", c.front_scale);
  m.finish();
}

void read_elevator(StrictMap m, ElevatorConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.ir_lowpass = m.non_negative("ir_lowpass", c.ir_lowpass);
  if (c.ir_lowpass >= 1) m.fail("ir_lowpass", "must be below 1");
  c.ir_floor = m.non_negative("ir_floor", c.ir_floor);
  if (c.ir_floor >= 1) m.fail("ir_floor", "must be below 1");
  c.threshold = m.non_negative("threshold", c.threshold);
  c.gain = m.non_negative("gain", c.gain);
  c.ctr_shift = m.number("ctr_shift", c.ctr_shift);
  c.fti_shift = m.number("fti_shift", c.fti_shift);
  c.hold = m.non_negative("hold", c.hold);
  m.finish();
}

void read_bjc(StrictMap m, BjcConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.c = m.number("c", c.c);
  c.a = m.number("a", c.a);
  c.b = m.number("b", c.b);
  c.up_threshold = m.number("up_threshold", c.up_threshold);
  if (c.up_threshold < 0 || c.up_threshold >= 1) m.fail("up_threshold", "must be in [0, 1)");
  c.up_gain = m.non_negative("up_gain", c.up_gain);
  c.contact_lowpass = m.non_negative("contact_lowpass", c.contact_lowpass);
  if (c.contact_lowpass >= 1) m.fail("contact_lowpass", "must be below 1");
  c.search_threshold = m.number("search_threshold", c.search_threshold);
  if (c.search_threshold < 0 || c.search_threshold >= 1)
    m.fail("search_threshold", "must be in [0, 1)");
  c.leak = m.non_negative("leak", c.leak);
  if (c.leak >= 1) m.fail("leak", "must be below 1");
  c.normalise_gain = m.non_negative("normalise_gain", c.normalise_gain);
  m.finish();
}

void read_us(StrictMap m, UsPreprocessingConfig& c) {
  c.enabled = m.boolean("enabled", c.enabled);
  c.w_input = m.number("w_input", c.w_input);
  c.w_self = m.number("w_self", c.w_self);
  c.bias = m.number("bias", c.bias);
  m.finish();
}

JointMap read_joint_map(StrictMap m, const JointMap& d) {
  JointMap j{m.number("mid_deg", d.mid), m.number("half_deg", d.half)};
  m.finish();
  return j;
}

void read_motors(StrictMap m, MotorMappingConfig& c) {
  c.tc_front = read_joint_map(m.map("tc_front"), c.tc_front);
  c.tc_middle = read_joint_map(m.map("tc_middle"), c.tc_middle);
  c.tc_hind = read_joint_map(m.map("tc_hind"), c.tc_hind);
  c.ctr = read_joint_map(m.map("ctr"), c.ctr);
  c.fti = read_joint_map(m.map("fti"), c.fti);
  c.bj = read_joint_map(m.map("bj"), c.bj);
  m.finish();
}

Gait parse_gait(const std::string& g) {
  return g == "tripod" ? Gait::kTripod : g == "tetrapod" ? Gait::kTetrapod : Gait::kWave;
}

void read_controller(StrictMap m, ControllerConfig& c) {
  read_controller_choice(m, c);
  c.rate_hz = m.positive("rate_hz", c.rate_hz);
  if (c.rate_hz < 1 || c.rate_hz > 1000) m.fail("rate_hz", "must be 1..1000 Hz");
  const auto nlc =
      gait_defaults(parse_gait(m.choice("gait", "wave", {"wave", "tetrapod", "tripod"})));
  c.nlc = nlc;
  StrictMap cpg = m.map("cpg");
  c.nlc.cpg.mi = cpg.number("mi", nlc.cpg.mi);
  if (c.nlc.cpg.mi < 0 || c.nlc.cpg.mi > 0.5) cpg.fail("mi", "must be in [0, 0.5]");
  c.nlc.cpg.pp_threshold = cpg.number("pp_threshold", nlc.cpg.pp_threshold);
  cpg.finish();
  c.nlc.delay_steps = m.integer("delay_steps", nlc.delay_steps);
  if (c.nlc.delay_steps < 0 || c.nlc.delay_steps > 200) m.fail("delay_steps", "must be 0..200");
  c.nlc.steer_left = m.number("steer_left", 1.0);
  c.nlc.steer_right = m.number("steer_right", 1.0);
  c.nlc.phase_switch = m.number("phase_switch", 0.0);
  c.nlc.initial_phase = m.number("initial_phase_deg", 0.0) * kDeg;
  if (std::abs(c.nlc.initial_phase) > 3600 * kDeg)
    m.fail("initial_phase_deg", "must be within +-3600 deg");
  c.latency_steps = m.integer("latency_steps", c.latency_steps);
  if (c.latency_steps < 0 || c.latency_steps > 20) m.fail("latency_steps", "must be 0..20");
  read_us(m.map("us_preprocessing"), c.us_preprocessing);
  read_bjc(m.map("bjc"), c.bjc);
  StrictMap lrc = m.map("lrc");
  read_searching(lrc.map("searching"), c.searching);
  read_elevator(lrc.map("elevator"), c.elevator);
  lrc.finish();
  read_motors(m.map("motors"), c.motors);
  m.finish();
}

void read_servo(StrictMap m, ServoConfig& c) {
  c.model = m.choice("model", "torque_speed", {"torque_speed", "ideal"}) == "ideal"
                ? ServoModel::kIdeal
                : ServoModel::kTorqueSpeed;
  c.gain = m.positive("gain", c.gain);
  c.stiffness = m.non_negative("stiffness", c.stiffness);
  c.holding = m.non_negative("holding", c.holding);
  m.finish();
}

void read_sensors(StrictMap m, SensorsConfig& c) {
  c.noise = m.non_negative("noise", c.noise);
  c.ir_range_m = m.non_negative("ir_range_m", c.ir_range_m);
  if (c.ir_range_m > 0.2) m.fail("ir_range_m", "must be at most 0.2 m (0 = the urdf's range)");
  m.finish();
}

void read_scale(StrictMap m, ScaleConfig& c) {
  const auto factor = [&m](const char* key, double& value, bool zero_ok) {
    value = zero_ok ? m.non_negative(key, value) : m.positive(key, value);
    if (value > 10) m.fail(key, "must be at most 10");
  };
  factor("mass", c.mass, false);
  if (c.mass < 0.5 || c.mass > 2) m.fail("mass", "must be 0.5..2");
  factor("effort", c.effort, false);
  if (c.effort < 0.25 || c.effort > 4) m.fail("effort", "must be 0.25..4");
  factor("foot_friction", c.foot_friction, true);
  factor("step_friction", c.step_friction, true);
  factor("body_friction", c.body_friction, true);
  factor("contact_stiffness", c.contact_stiffness, false);
  factor("sensor_noise", c.sensor_noise, true);
  m.finish();
}

// the scale factors, applied where each quantity lives (mass in the world, effort in the servo)
void apply_scale(Scenario& s) {
  const ScaleConfig& c = s.scale;
  s.world.mass_scale = c.mass;
  s.servo.effort_scale = c.effort;
  s.world.contact.friction *= c.foot_friction;
  s.world.contact.body_friction *= c.body_friction;
  s.world.contact.stiffness *= c.contact_stiffness;
  if (s.step) s.step->friction *= c.step_friction;
  for (auto& b : s.obstacles) b.friction *= c.step_friction;
  for (auto& p : s.terrain) p.friction *= c.step_friction;
  s.sensors.noise *= c.sensor_noise;
}

// the goal must lie ahead of the start, or a trial would begin in it
std::optional<GoalConfig> read_goal(StrictMap m, double start_x) {
  if (!m.has("x_min")) {
    m.finish();
    return std::nullopt;
  }
  GoalConfig g;
  g.x_min = m.number("x_min", g.x_min);
  if (g.x_min <= start_x)
    m.fail("x_min", "is behind the start (robot.start.x " + yaml_number(start_x) +
                        " m): the goal must lie ahead of it");
  m.finish();
  return g;
}

void read_outcome(StrictMap m, OutcomeConfig& o, double start_x) {
  o.flip_deg = m.positive("flip_deg", o.flip_deg);
  if (o.flip_deg > 89) m.fail("flip_deg", "must be below 90 deg");
  o.settle_s = m.non_negative("settle_s", o.settle_s);
  // the outcome check holds settle_s / dt samples: 60 s at 0.1 ms is 4.8 MB
  if (o.settle_s > 60) m.fail("settle_s", "must be at most 60 s");
  o.stuck_window_s = m.positive("stuck_window_s", o.stuck_window_s);
  o.stuck_progress_m = m.non_negative("stuck_progress_m", o.stuck_progress_m);
  o.foot_height_tolerance_m = m.positive("foot_height_tolerance_m", o.foot_height_tolerance_m);
  if (o.foot_height_tolerance_m > 0.03) m.fail("foot_height_tolerance_m", "must be at most 0.03 m");
  o.weight_fraction = m.positive("weight_fraction", o.weight_fraction);
  if (o.weight_fraction < 0.5 || o.weight_fraction > 1) m.fail("weight_fraction", "must be 0.5..1");
  o.goal = read_goal(m.map("goal"), start_x);
  m.finish();
}

}  // namespace

Scenario load_scenario(const std::string& name, const std::vector<std::string>& overrides) {
  const std::string path = shipped_path(name, "scenarios");
  return parse_scenario(read_text_file(path, "scenario"), path, overrides);
}

Scenario parse_scenario(const std::string& text, const std::string& path,
                        const std::vector<std::string>& overrides) {
  return parse_scenario_logged(text, path, overrides, nullptr);
}

Scenario parse_scenario_logged(const std::string& text, const std::string& path,
                               const std::vector<std::string>& overrides, KeyLog* log,
                               YAML::Node* effective) {
  YAML::Node root = parse_yaml_text(text, path);
  StrictMap(root, path, "");  // a document that is not a mapping takes no --set
  apply_overrides(root, overrides);
  Scenario s;
  s.source = path;
  StrictMap top(root, std::make_shared<const ReadContext>(ReadContext{path, overrides, log}), "");
  s.name = top.text("name", std::filesystem::path(path).stem().string());
  s.duration = top.positive("duration", s.duration);
  if (s.duration > 1e5) top.fail("duration", "must be at most 100000 s");
  read_world(top.map("world"), s);
  read_robot(top.map("robot"), s);
  read_servo(top.map("servo"), s.servo);
  read_sensors(top.map("sensors"), s.sensors);
  read_controller(top.map("controller"), s.controller);
  read_outcome(top.map("outcome"), s.outcome, s.robot.x);
  read_scale(top.map("scale"), s.scale);
  top.finish();
  apply_scale(s);
  const double every = 1.0 / (s.controller.rate_hz * s.world.dt);
  if (std::abs(every - std::round(every)) > 1e-6 || every < 1) {
    throw Error(located(path, 0, "controller.rate_hz must divide the physics rate 1/world.dt"));
  }
  // a trial's step count stays sane: 10^7 physics steps are about 40 minutes on one core
  if (s.duration / s.world.dt > 1e7)
    throw Error(located(path, 0, "duration / world.dt must be at most 10^7 physics steps"));
  YAML::Emitter out;
  out << root;
  s.canonical = out.c_str();
  if (effective) *effective = root;
  return s;
}

std::vector<BoxObstacle> scenario_boxes(const Scenario& s) {
  std::vector<BoxObstacle> boxes = s.obstacles;
  if (s.step) {
    BoxObstacle b;
    b.name = "step";
    b.size = Vec3(s.step->depth, s.step->width, s.step->height);
    b.center = Vec3(s.step->distance + s.step->depth / 2, 0.0, s.step->height / 2);
    b.friction = s.step->friction;
    boxes.push_back(b);
  }
  return boxes;
}

TerrainGeometry scenario_terrain(const Scenario& s) {
  TerrainGeometry t = build_terrain(s.terrain);
  std::vector<BoxObstacle> boxes = scenario_boxes(s);
  boxes.insert(boxes.end(), t.boxes.begin(), t.boxes.end());
  t.boxes = std::move(boxes);
  return t;
}

}  // namespace amosclimb

namespace amosclimb {
namespace {

// the smallest scenario: the built-in defaults around a robot
const char* kMinimalScenario =
    "robot: {urdf: ../models/amos2/amos2.urdf}\nworld: {step_obstacle: {}}\n";

// one terrain piece of each type, apart, and a goal: their keys' defaults for the reference
const char* kTerrainScenario =
    "robot: {urdf: ../models/amos2/amos2.urdf}\n"
    "outcome: {goal: {x_min: 1.0}}\n"
    "world: {terrain: [{type: step}, {type: stairs, distance: 2}, {type: gap, distance: 6},\n"
    "  {type: ramp, distance: 10}, {type: box}, {type: rough, distance: 12}]}\n";
const char* kPieceTypes[] = {"step", "stairs", "gap", "ramp", "box", "rough"};

// "world.terrain[2].width" -> the doc path "world.terrain.gap.width" and its table name
std::pair<std::string, std::string> piece_key(const std::string& path) {
  const size_t close = path.find(']');
  const int index = std::stoi(path.substr(14, close - 14));
  const std::string key = path.substr(close + 2);
  if (key == "type" || key == "friction") return {"world.terrain." + key, "world.terrain[]." + key};
  const std::string type = kPieceTypes[index];
  return {"world.terrain." + type + "." + key, "world.terrain[] " + type + "." + key};
}

void reference_row(std::ostringstream& o, const std::string& type, const std::string& value,
                   const std::string& doc_path, const std::string& shown) {
  const KeyDoc* d = find_key_doc(doc_path);
  o << "| `" << shown << "` | " << type << " | " << (d ? d->unit : "?") << " | `" << value << "` | "
    << (d ? d->meaning : "(undocumented)") << " |\n";
}

// the terrain pieces' keys with their defaults (not the reference scenario's placements)
void terrain_rows(std::ostringstream& o, const KeyLog& log) {
  std::set<std::string> seen;
  for (const auto& e : log) {
    if (e.path == "outcome.goal.x_min") reference_row(o, e.type, "none", e.path, e.path);
    if (e.path.rfind("world.terrain[", 0) != 0) continue;
    const auto [doc, shown] = piece_key(e.path);
    if (seen.insert(shown).second) reference_row(o, e.type, e.fallback, doc, shown);
    if (shown == "world.terrain[] rough.seed")
      reference_row(o, "2 numbers", "[2, 2]", "world.terrain.rough.size",
                    "world.terrain[] rough.size");
  }
}

}  // namespace

std::string effective_scenario_yaml(const std::string& path,
                                    const std::vector<std::string>& overrides) {
  KeyLog log;
  YAML::Node root;
  parse_scenario_logged(read_text_file(path, "scenario"), path, overrides, &log, &root);
  fill_defaults(root, log);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string scenario_reference_markdown(const std::string& path) {
  KeyLog log;
  const std::string source = path.empty() ? "scenarios/reference.yaml" : path;
  parse_scenario_logged(path.empty() ? kMinimalScenario : read_text_file(path, "scenario"), source,
                        {}, &log);
  std::ostringstream o;
  o << "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const auto& e : log) {
    if (e.path.find('[') == std::string::npos)
      reference_row(o, e.type, e.given ? e.value : e.fallback, e.path, e.path);
  }
  if (!path.empty()) return o.str();
  // the goal and the terrain pieces' keys, once per type
  KeyLog terrain;
  parse_scenario_logged(kTerrainScenario, source, {}, &terrain);
  terrain_rows(o, terrain);
  return o.str();
}

}  // namespace amosclimb
