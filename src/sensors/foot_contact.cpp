// foot contact from the measured normal force (ode contact-joint feedback) on the foot shape.
#include "amosclimb/sensors/readings.hpp"

namespace amosclimb {

double foot_contact_force(const World& world, const Sensor& sensor) {
  return world.shape_normal_force(sensor.link, sensor.collision);
}

double foot_contact_signal(double force_n, double threshold_n) {
  return force_n >= threshold_n ? -1.0 : 1.0;
}

}  // namespace amosclimb
