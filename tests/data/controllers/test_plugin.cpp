// a controller plug-in for the registry's tests; TEST_PLUGIN_MODE picks how it misbehaves:
// 0 holds its start posture, 1 throws in step, 2 returns a NaN, 3 returns 18 targets,
// 4 claims another abi version, 5 exports no entry point
#include <cmath>
#include <stdexcept>

#include "amosclimb/sdk/controller.hpp"

#ifndef TEST_PLUGIN_MODE
#define TEST_PLUGIN_MODE 0
#endif

namespace {

class Hold : public amosclimb::sdk::Controller {
 public:
  void reset(std::uint64_t, const amosclimb::sdk::Context& c) override {
    gain_ = c.params[0];
    lower_ = c.joint_lower;
  }
  amosclimb::sdk::Targets step(const amosclimb::sdk::Frame& f) override {
    if (TEST_PLUGIN_MODE == 1 && f.time_s > 0.2) throw std::runtime_error("the test plug-in gave up");
    amosclimb::sdk::Targets t = f.joint_angle;
    if (TEST_PLUGIN_MODE == 2 && f.time_s > 0.2) t[5] = std::nan("");
    ++steps_;
    return t;
  }
  std::vector<std::string> signal_names() const override { return {"steps", "gain"}; }
  void signal_values(std::vector<double>& v) const override {
    v.push_back(steps_);
    v.push_back(gain_);
  }

 private:
  double gain_ = 0.0;
  double steps_ = 0;
  std::array<double, amosclimb::sdk::kJoints> lower_{};
};

}  // namespace

#if TEST_PLUGIN_MODE == 3
extern "C" __attribute__((visibility("default"))) const amosclimb_controller_api*
amosclimb_controller_entry(void) {
  static const amosclimb_controller_api api = {
      AMOSCLIMB_SDK_ABI_VERSION, "short", nullptr, 0, nullptr, 0,
      [] { return static_cast<void*>(new int(0)); },
      [](void* self) { delete static_cast<int*>(self); },
      [](void*, uint64_t, const amosclimb_context*) { return 0; },
      [](void*, const amosclimb_frame* f, double* t, int, double*) {
        for (int j = 0; j < 18; ++j) t[j] = f->joint_angle_rad[j];
        return 18;
      },
      [](void*) { return ""; }};
  return &api;
}
#elif TEST_PLUGIN_MODE == 4
extern "C" __attribute__((visibility("default"))) const amosclimb_controller_api*
amosclimb_controller_entry(void) {
  static amosclimb_controller_api api{};
  api.abi_version = AMOSCLIMB_SDK_ABI_VERSION + 1;
  api.name = "future";
  return &api;
}
#elif TEST_PLUGIN_MODE == 5
extern "C" __attribute__((visibility("default"))) int not_a_controller(void) { return 0; }
#else
AMOSCLIMB_PLUGIN(Hold, "hold", {{"gain", 1.0, 0.0, 10.0, "-", "a number the tests set"}})
#endif
