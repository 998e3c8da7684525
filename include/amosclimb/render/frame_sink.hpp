#pragma once
// the frames of a running trial, as numbered pngs and/or piped into ffmpeg for a video. the
// renderer lives in its own shared module
// (libamosclimb_render.so, loaded only by `amosclimb render`), so that no other command
// maps OSMesa and its llvm: the entry point below is what the command line looks up.
#include <memory>
#include <string>

#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/render/renderer.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

struct FrameSinkConfig {
  CameraConfig camera;
  ShadingConfig shading;
  std::string out_dir;     // frames go to out_dir/frame_000000.png, ...; empty: no pngs
  std::string video_path;  // frames piped into ffmpeg, which writes this file; empty: none
  double fps = 30.0;       // the video's frame rate [1/s]
  std::string name;        // shown in the overlay
  bool overlay = true;     // time (and at the end the outcome) in the top left
};

// where the frames' wall time went, summed over the frames so far [s]
struct FrameProfile {
  long frames = 0;
  double render_s = 0.0;       // drawing (Renderer::last_times().draw_s)
  double shadow_s = 0.0;       // of render_s: the light map and the shadowed redraw
  double readback_s = 0.0;     // gl buffer to rgb image
  double overlay_s = 0.0;      // the text overlay and handing the frame on
  double render_wait_s = 0.0;  // what the trial waited for the render thread (the rest overlapped)
  double encode_s = 0.0;       // png encoding and writing (or piping), wherever it ran
  double encode_wait_s = 0.0;  // of encode_s, what the caller waited for (the rest was hidden)
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // snapshots the world's frame; it is rendered and written in the background, the newest
  // one held back
  virtual void write(const World& world) = 0;
  // writes the last frame with the outcome in its overlay and waits until all are written
  virtual void finish(const std::string& outcome) = 0;
  virtual long count() const = 0;
  virtual FrameProfile profile() const = 0;  // after finish()
};

std::unique_ptr<FrameSink> make_frame_sink(const RobotModel& model, const FrameSinkConfig& config);

}  // namespace amosclimb

// the module's entry point: a new sink, owned by the caller (errors as amosclimb::Error)
extern "C" amosclimb::FrameSink* amosclimb_create_frame_sink(
    const amosclimb::RobotModel& model, const amosclimb::FrameSinkConfig& config);
