#pragma once
// the controller interface and the two controllers: stand, and reactive climbing control.
#include <memory>
#include <string>
#include <vector>

#include "amosclimb/control/backbone_control.hpp"
#include "amosclimb/control/leg_reflexes.hpp"
#include "amosclimb/control/locomotion.hpp"
#include "amosclimb/control/motor_mapping.hpp"
#include "amosclimb/control/signals.hpp"
#include "amosclimb/control/us_preprocessing.hpp"

namespace amosclimb {

enum class ControllerType { kStand, kClimbing };

struct ControllerConfig {
  ControllerType type = ControllerType::kClimbing;
  double rate_hz = 20.0;  // control loop rate [Hz]
  int latency_steps = 0;  // control steps between a sensor reading and its command acting
  LocomotionConfig nlc;
  UsPreprocessingConfig us_preprocessing;
  BjcConfig bjc;
  SearchingConfig searching;
  ElevatorConfig elevator;
  MotorMappingConfig motors;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual MotorCommand step(const SensorFrame& sensors) = 0;
  // names and current values of the internal signals, for traces (same order)
  virtual void signal_names(std::vector<std::string>& names) const = 0;
  virtual void signal_values(std::vector<double>& values) const = 0;
};

std::unique_ptr<Controller> make_controller(const ControllerConfig& config);
// the posture a controller starts from (stance signals through the motor mapping)
MotorCommand stance_posture(const MotorMappingConfig& motors);

}  // namespace amosclimb
