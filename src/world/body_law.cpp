#include "amosclimb/world/body_law.hpp"

#include <algorithm>

namespace amosclimb {

double scaled_mass(const Link& link, const WorldConfig& config) {
  return config.mass_scale * link.mass;
}

Mat3 scaled_inertia(const Link& link, const WorldConfig& config) {
  return config.mass_scale * link.inertia;
}

double scaled_total_mass(const RobotModel& model, const WorldConfig& config) {
  return model.total_mass() * config.mass_scale;
}

double shape_friction(bool foot, double surface, const ContactConfig& contact) {
  return foot ? surface : std::min(surface, contact.body_friction);
}

}  // namespace amosclimb
