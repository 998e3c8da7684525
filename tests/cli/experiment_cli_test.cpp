// the experiment engine through the command line: a 2 x 2 vary through compare and check,
// refused inputs and directories, config, help and version.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "test_paths.hpp"

namespace amosclimb {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

// 2 heights x 2 frictions x 1 trial, half a simulated second each (every trial times out)
std::string vary_experiment(const std::string& dir, const std::string& extra = "") {
  const std::string path = dir + "/vary.yaml";
  test::write_file(path,
                   "name: vary2x2\nscenario: " + test::source_path("scenarios/step_13cm.yaml") +
                       "\nheights: [0.09, 0.125]\nvary:\n  world.contact.friction: [0.8, 1.0]\n"
                       "trials: 1\nseed: 5\nrandomize: {yaw_deg: 2, scale: {mass: {uniform: "
                       "{lo: 0.95, hi: 1.05}}}}\nset: [\"duration=0.5\"]\n" +
                       extra);
  return path;
}

bool empty_or_missing(const std::string& dir) {
  return !fs::exists(dir) || fs::is_empty(dir);
}

TEST(CliExperiment, TwoByTwoVaryGoesThroughCompareAndCheck) {
  const std::string dir = test::temp_dir("cli_vary");
  const std::string e = vary_experiment(dir);
  const auto r = run_cli("sweep " + e + " --out " + dir + "/a --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the table has a column per varied key; 12.5 cm keeps its digit
  EXPECT_NE(r.out.find("height"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("friction"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("12.5 cm"), std::string::npos) << r.out;
  const std::string summary = test::read_file(dir + "/a/summary.json");
  EXPECT_NE(summary.find("\"schema_version\": 2"), std::string::npos);
  EXPECT_NE(summary.find("\"time_to_climb_s\": null"), std::string::npos) << summary;
  const std::string csv = test::read_file(dir + "/a/summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_NE(csv.find("completed"), std::string::npos);
  const std::string trials = test::read_file(dir + "/a/trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 5) << trials;
  EXPECT_NE(trials.find("drawn.scale.mass"), std::string::npos);
  EXPECT_NE(trials.find("max_torque_ratio"), std::string::npos);
  EXPECT_EQ(trials.find(",,"), std::string::npos) << "empty cells must be null";
  // the 0-success plot works
  EXPECT_TRUE(fs::exists(dir + "/a/success_rate.png")) << r.err;

  // replay of a varied, randomised trial is exact
  const auto replay = run_cli("run --from " + dir + "/a --trial h0.125_friction0.8_t000");
  EXPECT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_NE(replay.out.find("final pose identical"), std::string::npos) << replay.out;

  // a second run of the same experiment compares equal in every cell
  ASSERT_EQ(run_cli("sweep " + e + " --out " + dir + "/b --quiet --jobs 2").exit_code, 0);
  const auto c = run_cli("compare " + dir + "/a " + dir + "/b --fail-if-worse 0.05");
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("fisher p"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("height 12.5 cm, friction 0.8"), std::string::npos) << c.out;
  const auto cj = run_cli("compare " + dir + "/a " + dir + "/b --json");
  EXPECT_NE(cj.out.find("\"newcombe95\""), std::string::npos) << cj.out;

  // check per cell: rate 0 passes, rate 0.99 fails, a cell the summary lacks is an error
  test::write_file(dir + "/zero.yaml",
                   "level: 0.05\ncells:\n  - {values: {height: 0.09, world.contact.friction: 0.8}, "
                   "rate: 0}\n");
  EXPECT_EQ(run_cli("check " + dir + "/a/summary.json " + dir + "/zero.yaml").exit_code, 0);
  test::write_file(dir + "/high.yaml",
                   "level: 0.05\ncells:\n  - {values: {height: 0.09, world.contact.friction: 0.8}, "
                   "rate: 0.99}\n");
  const auto high = run_cli("check " + dir + "/a/summary.json " + dir + "/high.yaml");
  EXPECT_EQ(high.exit_code, 1) << high.out;
  EXPECT_NE(high.out.find("FAIL"), std::string::npos);
  test::write_file(dir + "/missing.yaml",
                   "level: 0.05\ncells:\n  - {values: {height: 0.09, world.contact.friction: 0.7}, "
                   "rate: 0}\n");
  const auto missing = run_cli("check " + dir + "/a/summary.json " + dir + "/missing.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(
      missing.err.find(dir + "/missing.yaml:3: error: cell height 9 cm, friction 0.7 is missing"),
      std::string::npos)
      << missing.err;
}

TEST(CliExperiment, APlotFailurePrintsTheScriptsOwnError) {
  const std::string dir = test::temp_dir("cli_plot_error");
  fs::create_directories(dir + "/scripts");
  test::write_file(dir + "/scripts/plot_sweep.py",
                   "import sys\nsys.exit('plot_sweep: the axes are upside down')\n");
  const std::string e = vary_experiment(dir);
  ::setenv("AMOSCLIMB_SCRIPTS_DIR", (dir + "/scripts").c_str(), 1);
  const auto r = run_cli("sweep " + e + " --out " + dir + "/out --quiet --jobs 2");
  ::unsetenv("AMOSCLIMB_SCRIPTS_DIR");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.err.find("the plot script plot_sweep.py failed:\n  plot_sweep: the axes are upside down"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("matplotlib"), std::string::npos) << r.err;
}

TEST(CliExperiment, CompareWithNoCommonCellIsAnError) {
  const std::string dir = test::temp_dir("cli_compare_none");
  for (const char* h : {"0.09", "0.1"}) {
    test::write_file(dir + "/s" + h + ".json",
                     std::string("{\"schema_version\": 2, \"experiment\": \"x\", \"keys\": "
                                 "[\"world.step_obstacle.height\"], \"cells\": [{\"values\": "
                                 "{\"world.step_obstacle.height\": ") +
                         h +
                         "}, \"trials\": 2, \"successes\": 1, \"rate\": 0.5, \"wilson95\": [0, 1], "
                         "\"outcomes\": {\"climbed\": 1, \"stuck\": 1}}]}");
  }
  const auto r = run_cli("compare " + dir + "/s0.09.json " + dir + "/s0.1.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shares no cell with"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliExperiment, LimitTargetOutsideZeroOneIsRefused) {
  const std::string dir = test::temp_dir("cli_limit_target");
  const std::string e = vary_experiment(dir);
  for (const char* t : {"0", "1", "1.5", "-0.2", "x"}) {
    const auto r = run_cli(std::string("limit ") + e + " --target " + t + " --out " + dir + "/out");
    EXPECT_EQ(r.exit_code, 2) << t;
    EXPECT_NE(
        r.err.find(std::string("--target ") + t + ": error: each target must be a rate in (0, 1)"),
        std::string::npos)
        << r.err;
    EXPECT_TRUE(empty_or_missing(dir + "/out"));
  }
}

TEST(CliExperiment, OutHoldingAnotherExperimentIsRefusedBeforeAnyTrial) {
  const std::string dir = test::temp_dir("cli_foreign");
  const std::string a = vary_experiment(dir);
  ASSERT_EQ(run_cli("sweep " + a + " --out " + dir + "/out --quiet").exit_code, 0);
  const std::string other = dir + "/other.yaml";
  test::write_file(other, "scenario: " + test::source_path("scenarios/step_13cm.yaml") +
                              "\nheights: [0.1]\ntrials: 1\nset: [\"duration=0.5\"]\n");
  const auto r = run_cli("sweep " + other + " --out " + dir + "/out --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds another experiment"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/trials/h0.100_t000.json"));
}

TEST(CliExperiment, ASecondSweepIntoABusyDirectoryIsRefused) {
  const std::string dir = test::temp_dir("cli_lock");
  const std::string e = vary_experiment(dir);
  fs::create_directories(dir + "/out");
  const int fd = ::open((dir + "/out/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto r = run_cli("sweep " + e + " --out " + dir + "/out --quiet");
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("another sweep is writing to this directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/trials"));
}

TEST(CliExperiment, QuietPrintsNothingAndTheLockGoesWithTheSweep) {
  const std::string dir = test::temp_dir("cli_quiet");
  const std::string e = vary_experiment(dir);
  const auto r = run_cli("sweep " + e + " --out " + dir + "/out --quiet --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(fs::exists(dir + "/out/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/out/.lock"));
}

TEST(CliExperiment, AFinishedOutIsRefusedWithoutResumeOrForce) {
  const std::string dir = test::temp_dir("cli_finished");
  const std::string e = vary_experiment(dir);
  ASSERT_EQ(run_cli("sweep " + e + " --out " + dir + "/out --quiet --jobs 2").exit_code, 0);
  const auto stamp = fs::last_write_time(dir + "/out/trials/h0.090_friction0.8_t000.json");
  const auto again = run_cli("sweep " + e + " --out " + dir + "/out --quiet");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err, dir + "/out: error: holds a finished sweep (summary.json); --resume runs "
                             "only missing trials, --force runs every trial again\n");
  // --resume has nothing left to run; --force runs every trial again
  const auto resumed = run_cli("sweep " + e + " --out " + dir + "/out --resume --jobs 2");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("ran 0 trials"), std::string::npos) << resumed.err;
  EXPECT_EQ(fs::last_write_time(dir + "/out/trials/h0.090_friction0.8_t000.json"), stamp);
  const auto forced = run_cli("sweep " + e + " --out " + dir + "/out --force --jobs 2");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("ran 4 trials"), std::string::npos) << forced.err;
}

TEST(CliExperiment, ConfigFillsEveryDefault) {
  const auto r = run_cli("config " + test::source_path("scenarios/stand.yaml") +
                         " --set controller.cpg.mi=0.18");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"mi: 0.18", "latency_steps: 0", "body_friction: 0.35", "settle_s: 1",
                          "mass: 1", "delay_steps: 16"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  }
  const auto ref = run_cli("config --reference");
  ASSERT_EQ(ref.exit_code, 0);
  EXPECT_EQ(ref.out.find("(undocumented)"), std::string::npos) << ref.out;
  EXPECT_NE(ref.out.find("| `world.dt` | number | s | `0.01` |"), std::string::npos) << ref.out;
}

TEST(CliExperiment, ConfigFillsTheDefaultsOfListItems) {
  // a gap that gives its width only: every other key of the piece comes from the defaults
  const std::string path = test::temp_dir("config_list_items") + "/gap.yaml";
  test::write_file(path, "robot: {urdf: " + test::amos2_urdf() +
                             "}\nworld:\n  terrain:\n    - {type: gap, width: 0.12}\n");
  const auto r = run_cli("config " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key :
       {"width: 0.12", "depth: 0.1", "distance: 0.75", "before: 1.5", "after: 1.5", "lateral: 3"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
}

TEST(CliExperiment, BadSetNamesTheSetArgument) {
  const auto r = run_cli("config " + test::source_path("scenarios/stand.yaml") +
                         " --set controller.cpg.mi=fast");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--set controller.cpg.mi=fast: error: 'controller.cpg.mi' must be a number\n");
  const auto typo = run_cli("config " + test::source_path("scenarios/stand.yaml") +
                            " --set controller.cpg.mj=0.1");
  EXPECT_EQ(typo.err,
            "--set controller.cpg.mj=0.1: error: unknown key 'controller.cpg.mj' (did you mean "
            "'controller.cpg.mi'?)\n");
}

TEST(CliExperiment, HelpAndUnknownCommandsListTheCommands) {
  const auto help = run_cli("help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* c : {"sweep", "compare", "limit", "config", "render"})
    EXPECT_NE(help.out.find(std::string("  ") + c), std::string::npos) << c;
  const auto unknown = run_cli("sweeep");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("  compare"), std::string::npos) << unknown.err;
  const auto version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("amosclimb ", 0), 0u) << version.out;
}

}  // namespace
}  // namespace amosclimb
