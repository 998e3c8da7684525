// experiment and baseline files: strict yaml into plain structs.
#include <cmath>
#include <filesystem>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/experiment.hpp"
#include "strict_reader.hpp"

namespace amosclimb {
namespace {

Randomization read_randomization(StrictMap m) {
  Randomization r;
  r.start_distance_m = m.non_negative("start_distance_m", 0.0);
  r.lateral_offset_m = m.non_negative("lateral_offset_m", 0.0);
  r.yaw_deg = m.non_negative("yaw_deg", 0.0);
  r.cpg_phase = m.boolean("cpg_phase", false);
  r.sensor_noise = m.non_negative("sensor_noise", 0.0);
  m.finish();
  return r;
}

std::vector<double> read_heights(StrictMap& m) {
  if (!m.has("heights")) m.fail("heights", "is required");
  const auto heights = m.numbers("heights");
  if (heights.empty()) m.fail("heights", "must list at least one height");
  for (size_t i = 0; i < heights.size(); ++i) {
    if (!(heights[i] > 0) || heights[i] > 1.0) {
      m.fail("heights", "must be positive heights in metres (at most 1 m)");
    }
    // trial ids name heights in millimetres: two heights may not share one
    for (size_t k = 0; k < i; ++k) {
      if (std::lround(heights[i] * 1000) == std::lround(heights[k] * 1000)) {
        m.fail("heights", "must differ by at least 1 mm (trials are named by millimetre)");
      }
    }
  }
  return heights;
}

}  // namespace

Experiment load_experiment(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw Error(located(path, 0, "cannot open the experiment file"));
  const YAML::Node root = load_yaml_file(path);
  Experiment e;
  e.source = path;
  StrictMap top(root, path, "");
  e.name = top.text("name", std::filesystem::path(path).stem().string());
  const std::string scenario = top.text("scenario", "");
  if (scenario.empty()) top.fail("scenario", "is required");
  const auto base = std::filesystem::path(path).parent_path();
  e.scenario = (base / scenario).lexically_normal().string();
  e.heights = read_heights(top);
  e.trials = top.integer("trials", e.trials);
  if (e.trials < 1) top.fail("trials", "must be at least 1");
  const double seed = top.number("seed", 1.0);
  if (seed < 0 || seed != std::floor(seed)) top.fail("seed", "must be a non-negative integer");
  e.seed = static_cast<std::uint64_t>(seed);
  e.randomize = read_randomization(top.map("randomize"));
  for (const auto& n : top.list("set")) {
    if (!n.IsScalar()) top.fail("set", "must be a list of 'dotted.key=value' strings");
    e.overrides.push_back(n.Scalar());
  }
  top.finish();
  if (!std::filesystem::exists(e.scenario)) {
    throw Error(located(path, 0, "scenario '" + e.scenario + "' does not exist"));
  }
  YAML::Emitter out;
  out << root;
  e.canonical = out.c_str();
  return e;
}

Baseline load_baseline(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw Error(located(path, 0, "cannot open the baseline file"));
  const YAML::Node root = load_yaml_file(path);
  Baseline b;
  b.source = path;
  StrictMap top(root, path, "");
  b.level = top.positive("level", b.level);
  if (b.level >= 0.5) top.fail("level", "must be below 0.5");
  int i = 0;
  for (const auto& n : top.list("heights")) {
    StrictMap h(n, path, "heights[" + std::to_string(i++) + "]");
    BaselineRate r;
    r.height_m = h.positive("height_m", 0.0);
    if (!h.has("height_m")) h.fail("height_m", "is required");
    r.rate = h.number("rate", 1.0);
    if (r.rate < 0 || r.rate > 1) h.fail("rate", "must be in [0, 1]");
    h.finish();
    b.rates.push_back(r);
  }
  if (b.rates.empty()) top.fail("heights", "must list at least one height");
  top.finish();
  return b;
}

}  // namespace amosclimb
