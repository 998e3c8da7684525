// learning runs (experiment key `learning`): trials of a cell follow one another, each starting
// from the state the previous one left; reproducible from the seed, and a resumed run equals an
// uninterrupted one. Short trials of the adaptive controller close to a 13 cm step.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "test_paths.hpp"

namespace amosclimb {
namespace {

namespace fs = std::filesystem;

// two trials in one learning run: the robot starts near the step and reaches its echo
std::string learning_experiment(const std::string& learning = "learning: {trials_per_run: 2}") {
  return "name: learning\n"
         "scenario: " +
         test::source_path("scenarios/step_13cm.yaml") +
         "\n"
         "heights: [0.13]\n" +
         learning +
         "\n"
         "seed: 11\n"
         "randomize: {cpg_phase: true, sensor_noise: 0.02}\n"
         "set: [\"duration=8\", \"world.step_obstacle.distance=0.4\", "
         "\"controller.type=adaptive\", \"controller.params.learning_rate=2\"]\n";
}

nlohmann::json weights(const std::string& out, int trial) {
  return nlohmann::json::parse(
      test::read_file(out + "/learning/h0.130/t00" + std::to_string(trial) + "/weights.json"));
}

// every file under dir: its contents and write time
std::map<std::string, std::string> files_under(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& f : fs::recursive_directory_iterator(dir)) {
    if (!f.is_regular_file()) continue;
    const auto time = f.last_write_time().time_since_epoch().count();
    out[f.path().string()] = std::to_string(time) + " " + test::read_file(f.path().string());
  }
  return out;
}

class LearningRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir(std::string("learning_") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    test::write_file(dir_ + "/learning.yaml", learning_experiment());
  }
  std::string sweep(const std::string& out, const std::string& args = "") const {
    const auto r =
        test::run_cli("sweep " + dir_ + "/learning.yaml --out " + out + " --quiet " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return test::read_file(out + "/summary.json");
  }
  std::string dir_;
};

TEST_F(LearningRunTest, WeightsCarryOverAndTheRunIsReproducibleAndResumable) {
  const std::string a = dir_ + "/a", b = dir_ + "/b";
  const std::string summary = sweep(a, "--jobs 2");
  const auto first = weights(a, 0), second = weights(a, 1);
  EXPECT_GT(first["rho_cs"].get<double>(), 0.0) << "the first trial learned nothing";
  EXPECT_EQ(first["rho_start"], 0.0);
  EXPECT_EQ(second["rho_start"], first["rho_cs"]);  // carried from trial to trial
  EXPECT_EQ(second["trials"], 2);
  // the same experiment again: the same records and weights
  EXPECT_EQ(sweep(b, "--jobs 1"), summary);
  EXPECT_EQ(weights(b, 1), second);
  // the second trial lost (record and state): resume redoes it from the first trial's state
  fs::remove(b + "/trials/h0.130_t001.json");
  fs::remove_all(b + "/learning/h0.130/t001");
  EXPECT_EQ(sweep(b, "--resume"), summary);
  EXPECT_EQ(weights(b, 1), second);
}

// a replay starts the trial from its own starting state: its predecessor's (trial 1) or the start
// file (trial 0), copied to scratch, so the sweep's directory stays as it was
TEST_F(LearningRunTest, ReplayStartsATrialFromItsStartingState) {
  fs::create_directories(dir_ + "/start");
  test::write_file(dir_ + "/start/weights.json",
                   R"({"controller": "adaptive", "format": 1, "rho_cs": 0.5})");
  test::write_file(dir_ + "/start.yaml",
                   learning_experiment("learning: {trials_per_run: 2, start: start/weights.json}"));
  const std::string out = dir_ + "/out";
  ASSERT_EQ(test::run_cli("sweep " + dir_ + "/start.yaml --out " + out + " --quiet").exit_code, 0);
  ASSERT_EQ(weights(out, 0)["rho_start"], 0.5);
  ASSERT_GT(weights(out, 1)["rho_start"].get<double>(), 0.5) << "trial 0 learned nothing";
  const auto before = files_under(out);
  const std::string tmp = dir_ + "/tmp";  // where the replays make their scratch copies
  fs::create_directories(tmp);
  for (const char* id : {"h0.130_t001", "h0.130_t000"}) {
    const auto r = test::run_cli("run --from " + out + " --trial " + id, "TMPDIR=" + tmp);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("final pose identical"), std::string::npos) << r.out;
  }
  EXPECT_EQ(files_under(out), before) << "the replay wrote into the sweep's directory";
  EXPECT_TRUE(fs::is_empty(tmp)) << "a scratch copy was left behind";
  // the predecessor's state gone: an error naming it
  fs::rename(out + "/learning/h0.130/t000", dir_ + "/t000");
  const auto r = test::run_cli("run --from " + out + " --trial h0.130_t001");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(out + "/learning/h0.130/t000: error: the learning run's previous state "
                             "is missing"),
            std::string::npos)
      << r.err;
}

TEST_F(LearningRunTest, BadLearningKeysAreRefusedWithTheirLine) {
  const auto refused = [&](const std::string& learning) {
    test::write_file(dir_ + "/bad.yaml", learning_experiment(learning));
    const auto r = test::run_cli("sweep " + dir_ + "/bad.yaml --out " + dir_ + "/bad --quiet");
    EXPECT_EQ(r.exit_code, 2);
    return r.err;
  };
  const std::string file = dir_ + "/bad.yaml";
  EXPECT_NE(refused("learning: {trials_per_run: 0}").find(file + ":4:"), std::string::npos);
  EXPECT_NE(
      refused("learning: {trials_per_run: 0}").find("'learning.trials_per_run' must be 1..100000"),
      std::string::npos)
      << refused("learning: {trials_per_run: 0}");
  EXPECT_NE(refused("learning: {trials_per_run: 2, start: nowhere.json}").find("does not exist"),
            std::string::npos);
  EXPECT_NE(refused("trials: 2\nlearning: {trials_per_run: 2}").find("drop 'trials'"),
            std::string::npos);
  // a start file of another controller: refused before any trial runs
  fs::create_directories(dir_ + "/other");
  test::write_file(dir_ + "/other/weights.json", R"({"controller": "reactive", "format": 1})");
  const std::string err = refused("learning: {trials_per_run: 2, start: other/weights.json}");
  EXPECT_NE(err.find("is refused by controller 'adaptive'"), std::string::npos) << err;
  EXPECT_NE(err.find("not 'adaptive'"), std::string::npos) << err;
  // weights under another name would be read as none (a run from initial_weight): refused
  test::write_file(dir_ + "/other/learned.json",
                   R"({"controller": "adaptive", "format": 1, "rho_cs": 0.5})");
  const std::string misnamed = refused("learning: {trials_per_run: 2, start: other/learned.json}");
  EXPECT_NE(misnamed.find("holds learned.json but no weights.json"), std::string::npos) << misnamed;
  EXPECT_FALSE(fs::exists(dir_ + "/bad/trials")) << "a trial ran";
}

}  // namespace
}  // namespace amosclimb
