// benchmark (not a test): the renderer alone on the scenes of a 13 cm climb.
// usage: bench_render [WxH] [supersample] [shadows 0|1] [frames] [shadow map px]
// the trial runs once, keeping the shapes every half second; those scenes are then drawn in
// turn and the stages timed (median and mean per frame), png encoding included.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "amosclimb/experiment/scenario.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "amosclimb/render/png_writer.hpp"
#include "amosclimb/render/renderer.hpp"

using namespace amosclimb;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// cpu time of the whole process (gl's threads too) [s]: less disturbed by other jobs than wall
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Scene {
  std::vector<GeomView> geoms;
  Vec3 focus;
};

std::vector<Scene> climb_scenes(const RobotModel& model, const Scenario& s) {
  std::vector<Scene> scenes;
  const int trunk = std::max(model.link_index("trunk_rear"), 0);
  TrialHooks hooks;
  hooks.frame_interval_s = 0.5;
  hooks.on_frame = [&](const World& w) {
    scenes.push_back({w.geoms(), w.link_pose(trunk).position});
  };
  run_trial(model, s, 1, hooks);
  return scenes;
}

void report(const char* name, std::vector<double> t) {
  std::sort(t.begin(), t.end());
  double sum = 0;
  for (double v : t) sum += v;
  std::printf("  %-9s median %6.2f ms  mean %6.2f ms\n", name, 1e3 * t[t.size() / 2],
              1e3 * sum / t.size());
}

}  // namespace

int main(int argc, char** argv) {
  CameraConfig camera;
  camera.width = 640;
  camera.height = 480;
  if (argc > 1) std::sscanf(argv[1], "%dx%d", &camera.width, &camera.height);
  ShadingConfig shading;
  if (argc > 2) shading.supersample = std::atoi(argv[2]);
  if (argc > 3) shading.shadows = std::atoi(argv[3]) != 0;
  const int frames = argc > 4 ? std::atoi(argv[4]) : 200;
  if (argc > 5) shading.shadow_map_px = std::atoi(argv[5]);

  const Scenario scenario =
      load_scenario(AMOSCLIMB_SOURCE_DIR "/scenarios/step_13cm.yaml", {"duration=100"});
  const RobotModel model = load_urdf(scenario.robot.urdf);
  const std::vector<Scene> scenes = climb_scenes(model, scenario);
  Renderer renderer(model, camera, shading);
  const std::string png = (std::filesystem::temp_directory_path() / "bench_render.png").string();

  std::vector<double> draw, shadow, readback, encode, cpu;
  renderer.render(scenes[0].geoms, scenes[0].focus, "");  // the shaders compile here
  for (int k = 0; k < frames; ++k) {
    const Scene& s = scenes[k % scenes.size()];
    const double cpu0 = cpu_seconds();
    const Image img = renderer.render(s.geoms, s.focus, "T=1.00 S");
    cpu.push_back(cpu_seconds() - cpu0);
    draw.push_back(renderer.last_times().draw_s);
    shadow.push_back(renderer.last_times().shadow_s);
    readback.push_back(renderer.last_times().readback_s);
    const auto t0 = Clock::now();
    write_png(img, png);
    encode.push_back(seconds_since(t0));
  }
  std::printf("%d frames of %dx%d, supersample %d, shadows %s\n", frames, camera.width,
              camera.height, shading.supersample, shading.shadows ? "on" : "off");
  report("render", draw);
  report("(cpu)", cpu);
  report("shadow", shadow);
  report("read-back", readback);
  report("encode", encode);
  return 0;
}
