// python controllers: a class with reset(seed, context) and step(frame) -> 19 targets, called
// through pybind11 (the only python user besides the amosclimb package's bindings).
// built twice: into lib/amosclimb/libamosclimb_python.so, which embeds an interpreter in the
// trial's process, and into the amosclimb python package, which runs in its own.
#include "python_controller.hpp"

#include <pybind11/embed.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

namespace py = pybind11;
using namespace pybind11::literals;

namespace amosclimb {
namespace {

// "module:Class" or "path/file.py:Class"
py::object find_class(const std::string& spec) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw std::runtime_error("controller.python '" + spec + "' is not module:Class");
  const std::string where = spec.substr(0, colon), name = spec.substr(colon + 1);
  try {
    py::object module;
    if (where.size() > 3 && where.compare(where.size() - 3, 3, ".py") == 0) {
      py::module_ util = py::module_::import("importlib.util");
      py::object s = util.attr("spec_from_file_location")("amosclimb_user_controller", where);
      if (s.is_none()) throw std::runtime_error("cannot read " + where);
      module = util.attr("module_from_spec")(s);
      s.attr("loader").attr("exec_module")(module);
    } else {
      py::module_::import("sys").attr("path").attr("insert")(0, "");
      module = py::module_::import(where.c_str());
    }
    if (!py::hasattr(module, name.c_str()))
      throw std::runtime_error("'" + where + "' has no class " + name);
    py::object cls = module.attr(name.c_str());
    for (const char* method : {"reset", "step"}) {
      if (!py::hasattr(cls, method))
        throw std::runtime_error(name + " has no method " + method + "()");
    }
    return cls;
  } catch (const py::error_already_set& e) {
    throw std::runtime_error("cannot import '" + spec + "': " + python_one_line(e.what()));
  }
}

// a class's `params`: {name: default} or {name: (default, min, max, unit, meaning)}
std::vector<sdk::ParamSpec> declared(const py::object& cls) {
  std::vector<sdk::ParamSpec> specs;
  if (!py::hasattr(cls, "params")) return specs;
  for (const auto& kv : py::dict(cls.attr("params"))) {
    sdk::ParamSpec p;
    p.name = py::str(kv.first);
    if (py::isinstance<py::tuple>(kv.second) || py::isinstance<py::list>(kv.second)) {
      const py::sequence t = kv.second.cast<py::sequence>();
      if (t.size() > 0) p.fallback = t[0].cast<double>();
      if (t.size() > 2) p.min = t[1].cast<double>(), p.max = t[2].cast<double>();
      if (t.size() > 3) p.unit = py::str(t[3]);
      if (t.size() > 4) p.meaning = py::str(t[4]);
    } else {
      p.fallback = kv.second.cast<double>();
    }
    specs.push_back(p);
  }
  return specs;
}

class PythonController : public sdk::Controller {
 public:
  explicit PythonController(const std::string& spec)
      : cls_(find_class(spec)), names_(declared(cls_)) {
    try {
      self_ = cls_();
      namespace_ = py::module_::import("types").attr("SimpleNamespace");
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(python_one_line(e.what()));
    }
  }

  void reset(std::uint64_t seed, const sdk::Context& c) override {
    py::dict params;
    for (size_t k = 0; k < names_.size() && k < c.params.size(); ++k)
      params[py::str(names_[k].name)] = c.params[k];
    call([&] {
      self_.attr("reset")(seed, namespace_("control_rate_hz"_a = c.control_rate_hz,
                                           "joint_lower"_a = c.joint_lower,
                                           "joint_upper"_a = c.joint_upper, "params"_a = params,
                                           "state_dir"_a = c.state_dir));
    });
  }

  sdk::Targets step(const sdk::Frame& f) override {
    sdk::Targets t{};
    call([&] {
      const py::object out = self_.attr("step")(namespace_(
          "time_s"_a = f.time_s, "joint_angle"_a = f.joint_angle,
          "foot_contact"_a = f.foot_contact, "infrared"_a = f.infrared,
          "ultrasonic"_a = f.ultrasonic));
      const py::sequence seq = out.cast<py::sequence>();
      if (seq.size() != static_cast<size_t>(sdk::kJoints)) {
        throw std::runtime_error("step returned " + std::to_string(seq.size()) +
                                 " joint targets, expected " + std::to_string(sdk::kJoints));
      }
      for (int j = 0; j < sdk::kJoints; ++j) t[j] = seq[j].cast<double>();
    });
    return t;
  }

 private:
  template <class F>
  static void call(F&& f) {
    try {
      f();
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(python_one_line(e.what()));
    } catch (const py::cast_error& e) {
      throw std::runtime_error(std::string("step must return 19 numbers: ") + e.what());
    }
  }

  py::object cls_;
  std::vector<sdk::ParamSpec> names_;
  py::object self_;
  py::object namespace_;
};

}  // namespace

std::string python_one_line(std::string text) {
  // pybind11 puts the traceback after the message: keep the message
  const auto cut = text.find("\n\nAt:");
  if (cut != std::string::npos) text.resize(cut);
  for (char& ch : text) {
    if (ch == '\n') ch = ' ';
  }
  return text;
}

std::vector<sdk::ParamSpec> python_class_params(const std::string& spec) {
  ensure_interpreter();
  return declared(find_class(spec));
}

std::unique_ptr<sdk::Controller> make_python_class_controller(const std::string& spec) {
  ensure_interpreter();
  return std::make_unique<PythonController>(spec);
}

}  // namespace amosclimb
