#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "amosclimb/control/controller.hpp"
#include "amosclimb/core/error.hpp"

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

// an approach to an obstacle: the echo grows from nothing to near, then the robot is over it
std::vector<sdk::Frame> approach() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  std::vector<sdk::Frame> seq(400);
  for (size_t t = 0; t < seq.size(); ++t) {
    sdk::Frame& f = seq[t];
    f.time_s = t * 0.05;
    f.foot_contact.fill(-1.0);
    const double us = t < 300 ? std::min(0.95, t / 300.0 * 1.2) : 0.0;
    f.ultrasonic = {std::clamp(us + noise(rng), 0.0, 1.0), std::clamp(us + noise(rng), 0.0, 1.0)};
  }
  return seq;
}

// the adaptive controller's declared parameters with some set by name
sdk::Context context(const std::map<std::string, double>& set, const std::string& state_dir = "") {
  sdk::Context c;
  for (const auto& p : adaptive_params())
    c.params.push_back(set.count(p.name) ? set.at(p.name) : p.fallback);
  c.state_dir = state_dir;
  return c;
}

ControllerConfig adaptive() {
  ControllerConfig c;
  c.type = "adaptive";
  return c;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("amosclimb_adaptive_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(AdaptiveController, WithNoLearnedAndNoReflexPathItIsTheReactiveController) {
  auto reactive = make_controller(ControllerConfig{});
  auto adapt = make_controller(adaptive());
  reactive->reset(1, sdk::Context{});
  adapt->reset(1, context({{"reflex_weight", 0.0}, {"learn", 0.0}, {"hind_legs", 0.0}}));
  for (const auto& f : approach()) {
    const sdk::Targets a = reactive->step(f), b = adapt->step(f);
    for (int j = 0; j < kJoints; ++j) ASSERT_EQ(a[j], b[j]) << f.time_s << " " << j;
  }
}

TEST(AdaptiveController, LearnsOnAnApproachAndCarriesTheWeightToTheNextTrial) {
  TempDir dir;
  auto c = make_controller(adaptive());
  c->reset(1, context({}, dir.path.string()));
  for (const auto& f : approach()) c->step(f);
  const auto first = read_json(dir.path / "weights.json");
  EXPECT_EQ(first["controller"], "adaptive");
  EXPECT_EQ(first["trials"], 1);
  EXPECT_EQ(first["rho_start"], 0.0);
  EXPECT_GT(first["rho_cs"].get<double>(), 0.2);
  EXPECT_EQ(first["rho_ucs"], 1.0);  // the reflex weight is not learned
  // the next trial starts from it and adds to it
  auto next = make_controller(adaptive());
  next->reset(2, context({}, dir.path.string()));
  for (const auto& f : approach()) next->step(f);
  const auto second = read_json(dir.path / "weights.json");
  EXPECT_EQ(second["trials"], 2);
  EXPECT_EQ(second["rho_start"], first["rho_cs"]);
  EXPECT_GT(second["rho_cs"].get<double>(), first["rho_cs"].get<double>());
}

TEST(AdaptiveController, RefusesAWeightsFileOfAnotherControllerOrMalformed) {
  TempDir dir;
  fs::create_directories(dir.path);
  const fs::path file = dir.path / "weights.json";
  std::ofstream(file) << R"({"controller": "reactive", "format": 1, "rho_cs": 1})";
  auto c = make_controller(adaptive());
  try {
    c->reset(1, context({}, dir.path.string()));
    FAIL() << "accepted another controller's weights";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": error: weights of controller \"reactive\", not 'adaptive'");
  }
  std::ofstream(file) << "{not json";
  EXPECT_THROW(c->reset(1, context({}, dir.path.string())), Error);
}

// weights under another name would be read as none, a silent start from initial_weight
TEST(AdaptiveController, RefusesAStateDirWithoutWeightsJsonButOtherFiles) {
  TempDir dir;
  fs::create_directories(dir.path);
  std::ofstream(dir.path / "my_weights.json")
      << R"({"controller": "adaptive", "format": 1, "rho_cs": 0.5})";
  auto c = make_controller(adaptive());
  try {
    c->reset(1, context({}, dir.path.string()));
    FAIL() << "started without the weights";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.path.string() +
                  ": error: holds my_weights.json but no weights.json; the "
                  "adaptive controller reads its weights from weights.json (name a learning.start "
                  "file so)");
  }
  fs::rename(dir.path / "my_weights.json", dir.path / "weights.json");
  EXPECT_NO_THROW(c->reset(1, context({}, dir.path.string())));
}

TEST(AdaptiveController, DeclaresItsParametersWithUnitsAndRanges) {
  const auto params = controller_params(adaptive());
  ASSERT_FALSE(params.empty());
  EXPECT_EQ(params[0].name, "learning_rate");
  EXPECT_EQ(params[0].min, 0.0);  // a negative learning rate is refused at load
  for (const auto& p : params) {
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_LT(p.min, p.max) << p.name;
  }
}

}  // namespace
}  // namespace amosclimb
