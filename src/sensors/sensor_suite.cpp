// reads every sensor in the fixed controller order; the only place noise is drawn.
#include "amosclimb/sensors/sensor_suite.hpp"

#include "amosclimb/core/error.hpp"
#include "amosclimb/sensors/readings.hpp"

namespace amosclimb {
namespace {

const Sensor* find_sensor(const RobotModel& model, const std::string& name, SensorType type) {
  for (const auto& s : model.sensors) {
    if (s.name == name && s.type == type) return &s;
  }
  throw Error(
      located(model.source, 0,
              "the model lacks the " + std::string(to_string(type)) + " sensor '" + name + "'"));
}

}  // namespace

JointLayout JointLayout::from(const RobotModel& model) {
  JointLayout layout;
  for (int id = 0; id < kJoints; ++id) {
    const std::string name = joint_name(id);
    layout.model_index[id] = model.joint_index(name);
    if (layout.model_index[id] < 0) {
      throw Error(located(model.source, 0, "the model lacks the joint '" + name + "'"));
    }
  }
  return layout;
}

SensorSuite::SensorSuite(const RobotModel& model, const SensorsConfig& config, std::uint64_t seed)
    : config_(config), layout_(JointLayout::from(model)), rng_(seed) {
  for (int leg = 0; leg < kLegs; ++leg) {
    fc_[leg] = find_sensor(model, std::string("fc_") + leg_name(leg), SensorType::kContact);
    ir_[leg] = *find_sensor(model, std::string("ir_") + leg_name(leg), SensorType::kInfrared);
    if (config.ir_range_m > 0) ir_[leg].range_max = config.ir_range_m;
  }
  us_[0] = find_sensor(model, "us_left", SensorType::kUltrasonic);
  us_[1] = find_sensor(model, "us_right", SensorType::kUltrasonic);
}

SensorFrame SensorSuite::read(const World& world) {
  SensorFrame f;
  const double a = config_.noise;
  f.time = world.time();
  for (int id = 0; id < kJoints; ++id) {
    f.joint_angle[id] = add_noise(world.joint_angle(layout_.model_index[id]), a, -10, 10, rng_);
  }
  for (int leg = 0; leg < kLegs; ++leg) {
    f.foot_force[leg] = foot_contact_force(world, *fc_[leg]);
    f.fc[leg] = foot_contact_signal(f.foot_force[leg], fc_[leg]->threshold_n);
    f.ir[leg] = add_noise(infrared_reading(world, ir_[leg]), a, 0, 1, rng_);
  }
  for (int k = 0; k < 2; ++k)
    f.us[k] = add_noise(ultrasonic_reading(world, *us_[k]), a, 0, 1, rng_);
  return f;
}

}  // namespace amosclimb
