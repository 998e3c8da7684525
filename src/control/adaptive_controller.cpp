// the adaptive controller: the paper's reactive network plus ICO learning of the climbing onset
// (Goldschmidt et al. 2014). The learned weight is kept in controller.state_dir/weights.json,
// read at reset and written whenever it changes, so a learning run carries it from trial to trial.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "amosclimb/control/backbone_amplitude.hpp"
#include "amosclimb/control/ico_learning.hpp"
#include "amosclimb/control/rear_stage.hpp"
#include "amosclimb/control/trunk_grip.hpp"
#include "amosclimb/core/error.hpp"
#include "param_table.hpp"
#include "reactive_network.hpp"

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

constexpr const char* kName = "adaptive";
constexpr int kFormat = 1;

// the learner's parameters, then the grip's: controller.params' first entries
const std::vector<ParamRow<IcoConfig>>& ico_rows() {
  using C = IcoConfig;
  const C d;
  static const std::vector<ParamRow<C>> rows = {
      {{"learning_rate", d.learning_rate, 0.0, 10.0, "-",
        "mu: rho_cs gained per unit rise of the reflex input at full predictive input"},
       &C::learning_rate},
      {{"initial_weight", d.initial_weight, 0.0, 10.0, "-",
        "rho_cs when controller.state_dir holds no weights.json"},
       &C::initial_weight},
      {{"max_weight", d.max_weight, 0.0, 10.0, "-", "rho_cs is clamped to [0, max_weight]"},
       &C::max_weight},
      {{"reflex_weight", d.reflex_weight, 0.0, 10.0, "-",
        "rho_ucs, the reflex input's fixed weight"},
       &C::reflex_weight},
      {{"cs_on_us", d.cs_on, 0.0, 1.0, "-",
        "us reading where the predictive input starts (0.10: 36 cm)"},
       &C::cs_on},
      {{"cs_full_us", d.cs_full, 0.0, 1.0, "-",
        "us reading where the predictive input is full (0.35: 26 cm)"},
       &C::cs_full},
      {{"ucs_on_us", d.ucs_on, 0.0, 1.0, "-",
        "us reading where the reflex input starts (0.75: 10 cm)"},
       &C::ucs_on},
      {{"us_lowpass", d.lowpass, 0.0, 0.99, "-", "per-step smoothing of the us reading"},
       &C::lowpass},
      {{"learn", 1.0, 0.0, 1.0, "-", "1 learns online, 0 uses the weight unchanged"},
       nullptr,
       &C::learn},
  };
  return rows;
}

const std::vector<ParamRow<TrunkGripConfig>>& grip_rows() {
  using C = TrunkGripConfig;
  const C d;
  static const std::vector<ParamRow<C>> rows = {
      {{"trunk_grip", 1.0, 0.0, 1.0, "-",
        "1 grips with the trunk underside (world.trunk_material) while the backbone climbs, "
        "0 never grips"},
       nullptr,
       &C::enabled},
      {{"grip_hold_s", d.hold_s, 0.0, 60.0, "s",
        "the grip is kept this long after the backbone's last climbing behaviour"},
       &C::hold_s},
  };
  return rows;
}

IcoConfig ico_config(const std::vector<double>& p) {
  const IcoConfig c = read_params(ico_rows(), p, "adaptive");
  if (!(c.cs_on < c.cs_full && c.ucs_on < 1.0))
    throw Error("controller.params: cs_on_us < cs_full_us and ucs_on_us < 1 are required");
  if (c.initial_weight > c.max_weight)
    throw Error("controller.params.initial_weight: must not exceed max_weight");
  return c;
}

// the next n values of the controller's params
std::vector<double> take(const std::vector<double>& p, std::size_t& at, std::size_t n) {
  const auto first = p.begin() + static_cast<std::ptrdiff_t>(at);
  at += n;
  return {first, first + static_cast<std::ptrdiff_t>(n)};
}

// the stored weights: what a learning run carries from trial to trial
struct StoredWeights {
  double rho_cs = 0.0;
  double rho_start = 0.0;  // rho_cs at the start of the latest trial
  int trials = 0;          // trials that have run with this file
};

std::string weights_path(const std::string& state_dir) {
  return (fs::path(state_dir) / "weights.json").string();
}

// a state directory with files but no weights.json (a learning.start under another name) is
// refused: read as empty, the run would start at initial_weight without a word
void check_state_dir(const std::string& state_dir) {
  std::error_code ec;
  if (state_dir.empty() || !fs::is_directory(state_dir, ec)) return;
  std::vector<std::string> others;
  for (const auto& e : fs::directory_iterator(state_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == "weights.json") return;
    if (name != "weights.json.tmp") others.push_back(name);
  }
  if (others.empty()) return;
  std::sort(others.begin(), others.end());
  std::string list;
  for (const std::string& n : others) list += (list.empty() ? "" : ", ") + n;
  throw Error(state_dir + ": error: holds " + list +
              " but no weights.json; the adaptive controller reads its weights from "
              "weights.json (name a learning.start file so)");
}

StoredWeights read_weights(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": error: cannot read the weights file");
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error(path + ": error: not a json object");
  if (!j.contains("controller") || j["controller"] != kName) {
    throw Error(path + ": error: weights of controller " +
                (j.contains("controller") ? j["controller"].dump() : std::string("(none)")) +
                ", not '" + kName + "'");
  }
  if (j.value("format", 0) != kFormat)
    throw Error(path + ": error: format must be " + std::to_string(kFormat));
  if (!j.contains("rho_cs") || !j["rho_cs"].is_number() ||
      !std::isfinite(j["rho_cs"].get<double>()))
    throw Error(path + ": error: rho_cs must be a finite number");
  StoredWeights w;
  w.rho_cs = j["rho_cs"].get<double>();
  w.trials = j.value("trials", 0);
  return w;
}

void write_weights(const std::string& path, const StoredWeights& w, double rho_ucs) {
  nlohmann::json j;
  j["controller"] = kName;
  j["format"] = kFormat;
  j["rho_cs"] = w.rho_cs;
  j["rho_start"] = w.rho_start;
  j["rho_ucs"] = rho_ucs;
  j["trials"] = w.trials;
  // written beside, then renamed: a reader never sees half a file
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    if (!out) throw Error(tmp + ": error: cannot write the weights file");
  }
  fs::rename(tmp, path);
}

class AdaptiveController : public sdk::Controller {
 public:
  explicit AdaptiveController(const ControllerConfig& c)
      : network_(c), ico_(IcoConfig{}), grip_(TrunkGripConfig{}, c.rate_hz) {}

  void reset(std::uint64_t, const sdk::Context& context) override {
    // controller.params: the ico learner's, the grip's, the rear stage's, the backbone
    // amplitude's
    const std::vector<double>& p = context.params;
    if (p.size() != adaptive_params().size())
      throw Error("adaptive: expected " + std::to_string(adaptive_params().size()) +
                  " parameters, got " + std::to_string(p.size()));
    std::size_t at = 0;
    const IcoConfig c = ico_config(take(p, at, ico_rows().size()));
    const TrunkGripConfig grip =
        read_params(grip_rows(), take(p, at, grip_rows().size()), "adaptive");
    rear_config_ = rear_stage_config(take(p, at, rear_stage_params().size()));
    rear_ = RearStageDetector(rear_config_, context.control_rate_hz);
    amplitude_ = BackboneAmplitude(
        backbone_amplitude_config(take(p, at, backbone_amplitude_params().size())),
        context.control_rate_hz, context.joint_upper[kBackbone]);
    network_.reset();
    ico_ = IcoLearner(c);
    grip_ = TrunkGrip(grip, context.control_rate_hz);
    reflex_weight_ = c.reflex_weight;
    check_state_dir(context.state_dir);
    path_ = context.state_dir.empty() ? "" : weights_path(context.state_dir);
    stored_ = {c.initial_weight, c.initial_weight, 0};
    if (!path_.empty() && fs::exists(path_)) stored_ = read_weights(path_);
    ico_.set_weight(stored_.rho_cs);
    stored_.rho_start = ico_.weight();
    ++stored_.trials;
    if (!path_.empty()) {
      fs::create_directories(context.state_dir);
      save();
    }
  }

  sdk::Targets step(const sdk::Frame& s) override {
    const double before = ico_.weight();
    const double drive = ico_.step(s.ultrasonic[0], s.ultrasonic[1]);
    if (ico_.weight() != before && !path_.empty()) save();
    sdk::Targets targets = network_.step(s, drive);
    grip_.step(network_.backbone_neurons());
    adjust_rear_legs(targets, rear_.step(s), network_.swing(), rear_config_);
    targets[kBackbone] = amplitude_.step(s, targets[kBackbone]);
    return targets;
  }

  bool trunk_grip() const override { return grip_.grip(); }

  std::vector<std::string> signal_names() const override {
    auto n = network_.signal_names();
    for (const char* k :
         {"ico_cs", "ico_ucs", "ico_rho", "ico_out", "rear_reared", "rear_middle_lost",
          "rear_hind_lost", "rear_stage", "bj_amplitude_deg", "bj_blocked"})
      n.emplace_back(k);
    return n;
  }

  void signal_values(std::vector<double>& v) const override {
    network_.signal_values(v);
    for (double x : {ico_.cs(), ico_.ucs(), ico_.weight(), ico_.output(), rear_.reared(),
                     rear_.middle_lost(), rear_.hind_lost(), rear_.output(),
                     amplitude_.amplitude_deg(), amplitude_.blocked() ? 1.0 : 0.0})
      v.push_back(x);
  }

 private:
  void save() {
    stored_.rho_cs = ico_.weight();
    write_weights(path_, stored_, reflex_weight_);
  }

  ReactiveNetwork network_;
  IcoLearner ico_;
  TrunkGrip grip_;
  RearStageConfig rear_config_;
  RearStageDetector rear_{RearStageConfig{}, kControlRateHz};
  BackboneAmplitude amplitude_{BackboneAmplitudeConfig{}, kControlRateHz};
  double reflex_weight_ = 1.0;
  std::string path_;
  StoredWeights stored_;
};

// the ico learner's and the grip's parameters, the first of controller.params
}  // namespace

std::vector<sdk::ParamSpec> adaptive_params() {
  std::vector<sdk::ParamSpec> p = param_specs(ico_rows());
  for (auto& g : param_specs(grip_rows())) p.push_back(std::move(g));
  for (auto& r : rear_stage_params()) p.push_back(std::move(r));
  for (auto& b : backbone_amplitude_params()) p.push_back(std::move(b));
  return p;
}

std::unique_ptr<sdk::Controller> make_adaptive_controller(const ControllerConfig& config) {
  return std::make_unique<AdaptiveController>(config);
}

}  // namespace amosclimb
