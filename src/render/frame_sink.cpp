// renders each frame as the trial reaches it; the last one is kept to add the outcome later.
#include "amosclimb/render/frame_sink.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "amosclimb/render/png_writer.hpp"

namespace amosclimb {
namespace {

std::string frame_path(const std::string& dir, long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", index);
  return (std::filesystem::path(dir) / name).string();
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string time_text(const std::string& name, double t) {
  char text[64];
  std::snprintf(text, sizeof text, "  t=%.2f s", t);
  return name + text;
}

class PngFrameSink : public FrameSink {
 public:
  PngFrameSink(const RobotModel& model, const FrameSinkConfig& c)
      : renderer_(model, c.camera),
        config_(c),
        trunk_(std::max(model.link_index("trunk_rear"), 0)) {}

  void write(const World& world) override {
    last_ = renderer_.render(world.geoms(), world.link_pose(trunk_).position, "");
    profile_.render_s += renderer_.last_times().draw_s;
    profile_.readback_s += renderer_.last_times().readback_s;
    const auto overlay_start = Clock::now();
    last_time_ = world.time();
    Image shown = last_;
    if (config_.overlay)
      draw_overlay(shown, time_text(config_.name, last_time_), renderer_.palette());
    profile_.overlay_s += seconds_since(overlay_start);
    encode(shown, count_++);
    ++profile_.frames;
  }

  void finish(const std::string& outcome) override {
    if (count_ == 0 || !config_.overlay) return;
    draw_overlay(last_, time_text(config_.name, last_time_) + "  " + outcome, renderer_.palette());
    encode(last_, count_ - 1);
  }

  long count() const override { return count_; }
  FrameProfile profile() const override { return profile_; }

 private:
  Renderer renderer_;
  FrameSinkConfig config_;
  int trunk_;
  Image last_;
  double last_time_ = 0.0;
  long count_ = 0;
  FrameProfile profile_;

  // on this thread: all of it is waited for
  void encode(const Image& image, long index) {
    const auto start = Clock::now();
    write_png(image, frame_path(config_.out_dir, index));
    const double spent = seconds_since(start);
    profile_.encode_s += spent;
    profile_.encode_wait_s += spent;
  }
};

}  // namespace

std::unique_ptr<FrameSink> make_frame_sink(const RobotModel& model, const FrameSinkConfig& config) {
  return std::make_unique<PngFrameSink>(model, config);
}

}  // namespace amosclimb

amosclimb::FrameSink* amosclimb_create_frame_sink(const amosclimb::RobotModel& model,
                                                  const amosclimb::FrameSinkConfig& config) {
  return amosclimb::make_frame_sink(model, config).release();
}
