// controllers from shared libraries: the only dlopen of a controller; checks the entry point
// and the abi version before anything runs.
#include "plugin_controller.hpp"

#include <dlfcn.h>

#include <map>

#include "amosclimb/core/error.hpp"

namespace amosclimb {
namespace {

constexpr int kTargetCapacity = 64;  // room to see a plug-in return too many targets

class PluginController : public sdk::Controller {
 public:
  explicit PluginController(const amosclimb_controller_api& api)
      : api_(api), self_(api.create()), signals_(api.signal_count, 0.0) {
    if (!self_) throw Error("controller plug-in '" + std::string(api.name) + "': create failed");
  }
  ~PluginController() override { api_.destroy(self_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  void reset(std::uint64_t seed, const sdk::Context& c) override {
    amosclimb_context ctx{};
    ctx.control_rate_hz = c.control_rate_hz;
    for (int j = 0; j < sdk::kJoints; ++j) {
      ctx.joint_lower_rad[j] = c.joint_lower[j];
      ctx.joint_upper_rad[j] = c.joint_upper[j];
    }
    ctx.params = c.params.data();
    ctx.state_dir = c.state_dir.c_str();
    if (api_.reset(self_, seed, &ctx) != 0) fail("reset");
  }

  sdk::Targets step(const sdk::Frame& f) override {
    amosclimb_frame frame{};
    frame.time_s = f.time_s;
    std::copy(f.joint_angle.begin(), f.joint_angle.end(), frame.joint_angle_rad);
    std::copy(f.foot_contact.begin(), f.foot_contact.end(), frame.foot_contact);
    std::copy(f.infrared.begin(), f.infrared.end(), frame.infrared);
    std::copy(f.ultrasonic.begin(), f.ultrasonic.end(), frame.ultrasonic);
    double out[kTargetCapacity];
    const int n = api_.step(self_, &frame, out, kTargetCapacity, signals_.data());
    if (n < 0) fail("step");
    if (n != sdk::kJoints) {
      throw Error("plug-in '" + std::string(api_.name) + "' returned " + std::to_string(n) +
                  " joint targets, expected " + std::to_string(sdk::kJoints));
    }
    sdk::Targets t;
    std::copy(out, out + sdk::kJoints, t.begin());
    return t;
  }

  std::vector<std::string> signal_names() const override {
    return std::vector<std::string>(api_.signal_names, api_.signal_names + api_.signal_count);
  }
  void signal_values(std::vector<double>& v) const override {
    v.insert(v.end(), signals_.begin(), signals_.end());
  }

 private:
  [[noreturn]] void fail(const char* what) {
    const char* e = api_.last_error ? api_.last_error(self_) : nullptr;
    throw Error("plug-in '" + std::string(api_.name) + "' " + what + ": " +
                (e && *e ? e : "failed without a message"));
  }

  const amosclimb_controller_api& api_;
  void* self_;
  std::vector<double> signals_;
};

}  // namespace

const amosclimb_controller_api& load_plugin(const std::string& path) {
  // one load per library and process; never closed (workers exit)
  static std::map<std::string, const amosclimb_controller_api*> loaded;
  if (auto it = loaded.find(path); it != loaded.end()) return *it->second;
  if (path.empty()) throw Error("controller.type plugin needs controller.plugin: the library");
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) throw Error("cannot load the controller plug-in: " + std::string(dlerror()));
  const auto entry = reinterpret_cast<amosclimb_controller_entry_fn>(
      dlsym(lib, AMOSCLIMB_CONTROLLER_ENTRY));
  if (!entry)
    throw Error(path + " has no entry point " AMOSCLIMB_CONTROLLER_ENTRY " (see AMOSCLIMB_PLUGIN)");
  const amosclimb_controller_api* api = entry();
  if (!api) throw Error(path + ": " AMOSCLIMB_CONTROLLER_ENTRY " returned no table");
  if (api->abi_version != AMOSCLIMB_SDK_ABI_VERSION) {
    throw Error(path + " is built for controller ABI version " +
                std::to_string(api->abi_version) + ", this amosclimb has version " +
                std::to_string(AMOSCLIMB_SDK_ABI_VERSION) + " (rebuild it against this SDK)");
  }
  if (!api->create || !api->destroy || !api->reset || !api->step || !api->name)
    throw Error(path + ": the controller table lacks name, create, destroy, reset or step");
  loaded[path] = api;
  return *api;
}

std::vector<sdk::ParamSpec> plugin_params(const std::string& path) {
  const amosclimb_controller_api& api = load_plugin(path);
  std::vector<sdk::ParamSpec> specs;
  for (int k = 0; k < api.param_count; ++k) {
    const amosclimb_param& p = api.params[k];
    specs.push_back({p.name, p.fallback, p.min, p.max, p.unit ? p.unit : "",
                     p.meaning ? p.meaning : ""});
  }
  return specs;
}

std::unique_ptr<sdk::Controller> make_plugin_controller(const std::string& path) {
  return std::make_unique<PluginController>(load_plugin(path));
}

}  // namespace amosclimb
