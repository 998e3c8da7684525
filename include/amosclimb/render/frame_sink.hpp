#pragma once
// numbered png frames of a running trial. the renderer lives in its own shared module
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
  std::string out_dir;  // frames go to out_dir/frame_000000.png, ...
  std::string name;     // shown in the overlay
  bool overlay = true;  // time (and at the end the outcome) in the top left
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(const World& world) = 0;
  // rewrites the last frame with the outcome in its overlay
  virtual void finish(const std::string& outcome) = 0;
  virtual long count() const = 0;
};

std::unique_ptr<FrameSink> make_frame_sink(const RobotModel& model, const FrameSinkConfig& config);

}  // namespace amosclimb

// the module's entry point: a new sink, owned by the caller (errors as amosclimb::Error)
extern "C" amosclimb::FrameSink* amosclimb_create_frame_sink(
    const amosclimb::RobotModel& model, const amosclimb::FrameSinkConfig& config);
