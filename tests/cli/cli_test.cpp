// the command line: model summary, run output, and one-line setup errors with exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "test_paths.hpp"

namespace amosclimb {
namespace {

using test::run_cli;

// the number after "key": in a json text
double number_after(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\":");
  if (p == std::string::npos) return -1;
  return std::stod(json.substr(p + key.size() + 3));
}

TEST(CliModel, JsonHasTheSummaryKeys) {
  const auto r = run_cli("model " + test::amos2_urdf() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(number_after(r.out, "total_mass_kg"), 4.2, 0.042);
  EXPECT_EQ(number_after(r.out, "actuated_joints"), 19);
  EXPECT_NEAR(number_after(r.out, "leg_length_m"), 0.175, 0.005);
  for (const char* key : {"\"joints\"", "\"sensors\"", "\"effort\": 2.9", "\"velocity\"",
                          "\"lower\"", "\"parent\": \"trunk_front\"", "\"type\": \"ultrasonic\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
}

TEST(CliModel, TextSummaryNamesJointsAndSensors) {
  const auto r = run_cli("model " + test::amos2_urdf());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("actuated joints: 19"), std::string::npos);
  EXPECT_NE(r.out.find("us_left  ultrasonic on trunk_front"), std::string::npos);
}

TEST(CliModel, MissingUrdfIsExitTwoWithOneLine) {
  const auto r = run_cli("model /nonexistent/amos.urdf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/nonexistent/amos.urdf: error: cannot open the URDF file\n");
}

TEST(CliModel, MalformedXmlIsExitTwo) {
  const std::string dir = test::temp_dir("cli_xml");
  test::write_file(dir + "/bad.urdf", "<robot name=\"x\">\n<link name=\"a\">\n</robot>\n");
  const auto r = run_cli("model " + dir + "/bad.urdf");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/bad.urdf:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed XML"), std::string::npos) << r.err;
}

std::string scenario_with(const std::string& name, const std::string& body) {
  const std::string dir = test::temp_dir("cli_" + name);
  const std::string path = dir + "/s.yaml";
  test::write_file(path, body);
  return path;
}

const std::string kUrdfLine = "robot:\n  urdf: " + test::amos2_urdf() + "\n";

TEST(CliRun, UnknownKeyNamesFileLineAndKey) {
  const auto path =
      scenario_with("unknown", "duration: 1\nworld:\n  obstacle_hieght: 3\n" + kUrdfLine);
  const auto r = run_cli("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":3:3: error: unknown key 'world.obstacle_hieght'\n");
}

TEST(CliRun, WrongTypeNamesTheKey) {
  const auto path = scenario_with("type", "duration: soon\n" + kUrdfLine);
  const auto r = run_cli("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, path + ":1:11: error: 'duration' must be a number\n");
}

TEST(CliRun, SetIsCheckedLikeTheFile) {
  const auto r =
      run_cli("run " + test::source_path("scenarios/stand.yaml") + " --set world.dtt=0.001");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'world.dtt'"), std::string::npos) << r.err;
  const auto bad =
      run_cli("run " + test::source_path("scenarios/stand.yaml") + " --set world.dt=-1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'world.dt' must be 0.0001..0.02 s"), std::string::npos) << bad.err;
}

TEST(CliRun, MissingScenarioAndMissingUrdf) {
  const auto r = run_cli("run /nonexistent/s.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/nonexistent/s.yaml: error: cannot open the scenario file\n");
  const auto path = scenario_with("nourdf", "duration: 1\nrobot:\n  urdf: missing.urdf\n");
  const auto u = run_cli("run " + path);
  EXPECT_EQ(u.exit_code, 2);
  EXPECT_NE(u.err.find("missing.urdf: error: cannot open the URDF file"), std::string::npos)
      << u.err;
}

TEST(CliRun, TraceIsNotWrittenOnASetupError) {
  const std::string dir = test::temp_dir("cli_trace");
  const auto r = run_cli("run " + test::source_path("scenarios/stand.yaml") +
                         " --set duration=-1 --trace " + dir + "/t.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/t.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/t.csv.tmp"));
}

TEST(CliRun, JsonHasTheResultKeys) {
  const std::string dir = test::temp_dir("cli_json");
  const auto r = run_cli("run " + test::source_path("scenarios/stand.yaml") +
                         " --set duration=1 --json --trace " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"outcome\": \"completed\"", "\"sim_time_s\"", "\"wall_time_s\"",
                          "\"real_time_factor\"", "\"max_torque_ratio\"", "\"trunk_height_m\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  const std::string trace = test::read_file(dir + "/t.csv");
  EXPECT_EQ(trace.rfind("time,target_R1_TC,angle_R1_TC,torque_R1_TC,", 0), 0u);
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 21);  // header + 20 control steps
}

// a terrain piece's key is addressable by its index, in --set as in vary and randomize
TEST(CliRun, TerrainPieceKeysCanBeSet) {
  const auto r = run_cli("config " + test::source_path("scenarios/stairs_3x08cm.yaml") +
                         " --set world.terrain[0].rise=0.06");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rise: 0.06"), std::string::npos) << r.out;
}

// a renamed key still works for one release, with one warning line naming the new name
TEST(CliRun, RenamedKeyWorksWithAWarning) {
  const auto r = run_cli("run " + test::source_path("scenarios/stand.yaml") +
                         " --set duration=0.5 --set world.contact.friction_solve=lcp --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 'world.contact.friction_solve' is now 'world.ode.friction_solve' "
                       "(the old name goes in 0.4)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// a value that made ode give up (gravity 1e308) is stopped by its key's range, by name
TEST(CliRun, AValueThatWouldAbortOdeIsRefusedByItsKey) {
  const auto r = run_cli("run " + test::source_path("scenarios/stand.yaml") +
                         " --set 'world.gravity=[0, 0, 1e308]'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'world.gravity' must be -100..100 m/s^2"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}

// the console names the cell (step height, the command line's settings), times as steps
TEST(CliRun, TheLineNamesTheCellNotTheScenarioFile) {
  const std::string s = test::source_path("scenarios/step_13cm.yaml");
  const auto r = run_cli("run " + s + " --height 0.14 --set duration=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("h0.140: timeout after 0.1 s (seed 1)", 0), 0u) << r.out;
  const auto off = run_cli("run " + s + " --set duration=0.1 --set controller.bjc.enabled=false");
  EXPECT_EQ(off.out.rfind("h0.130 controller.bjc.enabled=false: timeout after 0.1 s", 0), 0u)
      << off.out;
  const auto stand = run_cli("run " + test::source_path("scenarios/stand.yaml") +
                             " --set duration=0.05");
  EXPECT_EQ(stand.out.rfind("stand: completed after 0.05 s", 0), 0u) << stand.out;
}

TEST(CliRun, HeightMustBePositive) {
  const auto r = run_cli("run " + test::source_path("scenarios/step_13cm.yaml") + " --height -0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--height"), std::string::npos);
}

// output that never reaches its file is a failure, not an exit 0
TEST(CliExitCodes, AFailedWriteToStandardOutputExitsTwo) {
  for (const std::string& args : std::vector<std::string>{
           "run " + test::source_path("scenarios/stand.yaml") + " --set duration=0.1 --json",
           std::string("config --reference"), "model " + test::amos2_urdf() + " --json"}) {
    const std::string cmd = std::string(AMOSCLIMB_BINARY) + " " + args + " >/dev/full 2>/dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 2) << args;
  }
  const std::string err = test::temp_dir("full_stdout") + "/err.txt";
  const std::string cmd = std::string(AMOSCLIMB_BINARY) + " config --reference >/dev/full 2>" + err;
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_EQ(test::read_file(err),
            "amosclimb: error: cannot write the standard output (No space left on device)\n");
}

}  // namespace
}  // namespace amosclimb
