// the render subcommand end to end: frames on disk, no display needed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "amosclimb/render/png_writer.hpp"
#include "test_paths.hpp"

namespace amosclimb {
namespace {

namespace fs = std::filesystem;

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::string stand() {
  return test::source_path("scenarios/stand.yaml");
}

TEST(CmdRender, WritesOneValidPngPerFrameWithoutADisplay) {
  ::unsetenv("DISPLAY");
  const std::string dir = test::temp_dir("cmd_render_frames");
  const auto r = test::run_cli("render " + stand() + " --out " + dir +
                               " --fps 10 --duration 1 --size 320x240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("10 frames"), std::string::npos) << r.out;
  std::set<std::string> want;
  for (int k = 0; k < 10; ++k) want.insert("frame_00000" + std::to_string(k) + ".png");
  EXPECT_EQ(files_in(dir), want);
  for (const auto& name : want) {
    const Image img = read_png(dir + "/" + name);
    EXPECT_EQ(img.width, 320) << name;
    EXPECT_EQ(img.height, 240) << name;
  }
}

TEST(CmdRender, OldFramesAreReplaced) {
  const std::string dir = test::temp_dir("cmd_render_old");
  test::write_file(dir + "/frame_000099.png", "stale");
  test::write_file(dir + "/notes.txt", "kept");
  const auto r = test::run_cli("render " + stand() + " --out " + dir +
                               " --fps 4 --duration 0.5 --size 64x48 --camera chase --no-overlay");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(dir),
            (std::set<std::string>{"frame_000000.png", "frame_000001.png", "notes.txt"}));
}

// the rough piece's heightfield is drawn: bumps change the ground's pixels in front of the robot
TEST(CmdRender, RoughGroundIsDrawn) {
  const auto frame = [](const std::string& name, const std::string& sets) {
    const std::string dir = test::temp_dir("cmd_render_" + name);
    const auto r = test::run_cli("render " + stand() + " --out " + dir +
                                 " --fps 1 --duration 1 --size 160x120 --no-overlay" + sets);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_png(dir + "/frame_000000.png");
  };
  const Image flat = frame("flat", "");
  const Image rough = frame(
      "rough",
      " --set 'world.terrain=[{type: rough, amplitude: 0.1, wavelength: 0.3, distance: 0.5}]'");
  ASSERT_EQ(flat.rgb.size(), rough.rgb.size());
  size_t changed = 0;
  for (size_t i = 0; i < flat.rgb.size(); ++i) changed += flat.rgb[i] != rough.rgb[i];
  EXPECT_GT(changed, flat.rgb.size() / 50);
}

TEST(CmdRender, BadCameraIsASetupError) {
  const auto r = test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_cam") +
                               " --camera top");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--camera: error: expected side, track, chase or front, got 'top'\n");
}

TEST(CmdRender, BadSizeIsASetupError) {
  const auto r = test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_size") +
                               " --size 640by480");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--size: error: expected WIDTHxHEIGHT in pixels, got '640by480'\n");
}

TEST(CmdRender, BadFpsIsASetupError) {
  const auto r = test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_fps") +
                               " --fps 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--fps: error: must be in (0, 1000] frames per second\n");
}

TEST(CmdRender, SameSeedGivesByteIdenticalFrames) {
  const std::string dirs[2] = {test::temp_dir("cmd_render_seed_a"),
                               test::temp_dir("cmd_render_seed_b")};
  for (const auto& dir : dirs) {
    const auto r = test::run_cli("render " + test::source_path("scenarios/step_13cm.yaml") +
                                 " --out " + dir + " --fps 5 --duration 2 --size 160x120 --seed 7");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("10 frames"), std::string::npos) << r.out;
  }
  const auto names = files_in(dirs[0]);
  ASSERT_EQ(names.size(), 10u);
  EXPECT_EQ(files_in(dirs[1]), names);
  for (const auto& name : names) {
    EXPECT_EQ(test::read_file(dirs[0] + "/" + name), test::read_file(dirs[1] + "/" + name)) << name;
  }
}

TEST(CmdRender, ProfileSplitsTheFrameTime) {
  const auto r =
      test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_profile") +
                    " --fps 10 --duration 0.5 --size 64x48 --camera track --profile");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line :
       {"profile: 5 frames of 64x48, aa 1, per frame:", "  physics ", "  render ", "for the shadow",
        "  read-back ", "  encode ", "hidden behind the next frames", "  wall "}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
  }
}

TEST(CmdRender, NeedsAnOutDirOrAVideo) {
  const auto r = test::run_cli("render " + stand() + " --duration 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--out: error: needs a directory, or --video F.mp4\n");
}

TEST(CmdRender, BadAaIsASetupError) {
  const auto r =
      test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_aa") + " --aa 4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--aa: error: must be 1 or 2, got 4\n");
}

TEST(CmdRender, SupersampledFramesHaveTheAskedSize) {
  const std::string dir = test::temp_dir("cmd_render_aa2");
  const auto r = test::run_cli("render " + stand() + " --out " + dir +
                               " --fps 4 --duration 0.5 --size 80x60 --aa 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image img = read_png(dir + "/frame_000001.png");
  EXPECT_EQ(img.width, 80);
  EXPECT_EQ(img.height, 60);
}

// frames straight into ffmpeg's stdin: a video, and no png anywhere
TEST(CmdRender, VideoIsPipedWithoutPngs) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  const std::string dir = test::temp_dir("cmd_render_pipe");
  const auto r = test::run_cli("render " + stand() + " --video " + dir +
                               "/v.mp4 --fps 10 --duration 1 --size 65x49");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("10 frames into " + dir + "/v.mp4"), std::string::npos) << r.out;
  EXPECT_EQ(files_in(dir), std::set<std::string>{"v.mp4"});
  EXPECT_GT(fs::file_size(dir + "/v.mp4"), 1000u);
}

TEST(CmdRender, AVideoFfmpegCannotWriteIsAnError) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  const auto r =
      test::run_cli("render " + stand() + " --video /nonexistent/v.mp4 --duration 1 --size 64x48");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/v.mp4: error: ffmpeg"), std::string::npos) << r.err;
}

TEST(CmdRender, VideoWithoutFfmpegSaysHowToGetIt) {
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", "/nonexistent", 1);
  const auto r =
      test::run_cli("render " + stand() + " --out " + test::temp_dir("cmd_render_video") +
                    " --duration 0.2 --video out.mp4");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--video: error: ffmpeg is not installed (apt-get install ffmpeg)\n");
}

}  // namespace
}  // namespace amosclimb

namespace amosclimb {
namespace {

TEST(CmdRenderFrom, RendersARecordedSweepTrial) {
  const std::string dir = test::temp_dir("render_from");
  test::write_file(dir + "/e.yaml",
                   "name: e\nscenario: " + test::source_path("scenarios/stand.yaml") +
                       "\nheights: [0.1]\ntrials: 1\nseed: 3\nset: [\"duration=0.5\"]\n");
  ASSERT_EQ(test::run_cli("sweep " + dir + "/e.yaml --out " + dir + "/sweep --quiet").exit_code, 0);
  const auto r = test::run_cli("render --from " + dir + "/sweep --trial h0.100_t000 --out " + dir +
                               "/frames --fps 10 --size 64x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 frames"), std::string::npos) << r.out;
  const auto bad =
      test::run_cli("render --from " + dir + "/sweep --trial h9.999_t000 --out " + dir + "/x");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("has no trial 'h9.999_t000'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace amosclimb
