#pragma once
// loads the renderer module on demand (dlopen), so other commands never map OSMesa.
#include <memory>

#include "amosclimb/render/frame_sink.hpp"

namespace amosclimb::cli {

// the module from $AMOSCLIMB_RENDER_MODULE, else the one built beside this binary
std::unique_ptr<FrameSink> load_frame_sink(const RobotModel& model, const FrameSinkConfig& config);

}  // namespace amosclimb::cli
