// the amosclimb python package's native part (_amosclimb): one trial in this process, a
// step-by-step trial handle, and python controllers run by this interpreter.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/report.hpp"
#include "amosclimb/experiment/scenario.hpp"
#include "amosclimb/experiment/shipped.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "control/plugin_controller.hpp"
#include "python_controller.hpp"

namespace py = pybind11;

namespace amosclimb {

// this interpreter is the one that runs python controllers here
void ensure_interpreter() {}

namespace {

std::string run_json(const std::string& scenario, const std::vector<std::string>& sets,
                     std::uint64_t seed) {
  const Scenario s = load_scenario(scenario, sets);
  const RobotModel model = load_urdf(s.robot.urdf);
  // a python controller runs in this thread, under the lock the caller holds
  return trial_result_json(run_trial(model, s, seed), s.name);
}

// a trial driven from python one control step at a time: the trial loop runs in a thread
// whose controller hands each frame over and waits for the targets
class SteppedTrial {
 public:
  SteppedTrial(const std::string& scenario, const std::vector<std::string>& sets,
               std::uint64_t seed)
      : scenario_(load_scenario(scenario, sets)),
        model_(load_urdf(scenario_.robot.urdf)),
        seed_(seed) {}
  ~SteppedTrial() { stop(); }

  py::object reset() {
    stop();
    {
      std::lock_guard<std::mutex> lock(m_);
      state_ = State{};
    }
    Scenario s = scenario_;
    s.controller.type = "external";
    s.controller.params.clear();
    set_external_controller([this] { return std::make_unique<Relay>(*this); });
    worker_ = std::thread([this, s] {
      const TrialResult r = run_trial(model_, s, seed_);
      std::lock_guard<std::mutex> lock(m_);
      state_.result = trial_result_json(r, s.name);
      state_.done = true;
      cv_.notify_all();
    });
    return wait_frame();
  }

  py::tuple step(const std::vector<double>& targets) {
    if (targets.size() != static_cast<size_t>(sdk::kJoints))
      throw Error("Trial.step: needs 19 joint targets, got " + std::to_string(targets.size()));
    {
      std::lock_guard<std::mutex> lock(m_);
      if (!worker_.joinable()) throw Error("Trial.step: call reset() first");
      if (state_.done) return py::make_tuple(py::none(), true);
      std::copy(targets.begin(), targets.end(), state_.targets.begin());
      state_.has_targets = true;
      state_.has_frame = false;
      cv_.notify_all();
    }
    py::object frame = wait_frame();
    std::lock_guard<std::mutex> lock(m_);
    return py::make_tuple(frame, state_.done);
  }

  std::string result() {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (!worker_.joinable()) throw Error("Trial.result: call reset() first");
    }
    stop();
    return state_.result;
  }

 private:
  struct State {
    sdk::Frame frame;
    sdk::Targets targets{};
    bool has_frame = false, has_targets = false, done = false, abort = false;
    std::string result;
  };

  // the controller inside the trial: hands frames to python, waits for its targets
  class Relay : public sdk::Controller {
   public:
    explicit Relay(SteppedTrial& t) : t_(t) {}
    void reset(std::uint64_t, const sdk::Context&) override {}
    sdk::Targets step(const sdk::Frame& f) override {
      std::unique_lock<std::mutex> lock(t_.m_);
      t_.state_.frame = f;
      t_.state_.has_frame = true;
      t_.cv_.notify_all();
      t_.cv_.wait(lock, [&] { return t_.state_.has_targets || t_.state_.abort; });
      if (t_.state_.abort) throw Error("the python driver let go of the trial");
      t_.state_.has_targets = false;
      return t_.state_.targets;
    }

   private:
    SteppedTrial& t_;
  };

  py::object wait_frame() {
    sdk::Frame f;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(m_);
      cv_.wait(lock, [&] { return state_.has_frame || state_.done; });
      if (state_.done) return py::none();
      f = state_.frame;
    }
    py::dict d;
    d["time_s"] = f.time_s;
    d["joint_angle"] = f.joint_angle;
    d["foot_contact"] = f.foot_contact;
    d["infrared"] = f.infrared;
    d["ultrasonic"] = f.ultrasonic;
    return std::move(d);
  }

  void stop() {
    if (!worker_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(m_);
      state_.abort = true;
      cv_.notify_all();
    }
    py::gil_scoped_release release;
    worker_.join();
  }

  Scenario scenario_;
  RobotModel model_;
  std::uint64_t seed_;
  std::thread worker_;
  std::mutex m_;
  std::condition_variable cv_;
  State state_;
};

}  // namespace
}  // namespace amosclimb

PYBIND11_MODULE(_amosclimb, m) {
  using namespace amosclimb;
  static const PythonDoor door{python_class_params, make_python_class_controller};
  set_python_door(&door);
  py::register_exception<Error>(m, "Error", PyExc_ValueError);
  m.def("set_data_dir", &set_data_dir);
  m.def("data_dir", &data_dir);
  m.def("run_json", &run_json, py::arg("scenario"), py::arg("sets"), py::arg("seed"));
  m.def("controllers", [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& c : registered_controllers()) out.emplace_back(c.name, c.meaning);
    return out;
  });
  py::class_<SteppedTrial>(m, "SteppedTrial")
      .def(py::init<const std::string&, const std::vector<std::string>&, std::uint64_t>())
      .def("reset", &SteppedTrial::reset)
      .def("step", &SteppedTrial::step)
      .def("result", &SteppedTrial::result);
  m.attr("version") = AMOSCLIMB_VERSION;
}
