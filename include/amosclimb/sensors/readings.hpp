#pragma once
// one function per sensor kind: the physical reading of one sensor in the world.
#include "amosclimb/core/rng.hpp"
#include "amosclimb/model/robot_model.hpp"
#include "amosclimb/world/world.hpp"

namespace amosclimb {

// foot contact: measured normal force on the sensing collision shape [N]
double foot_contact_force(const World& world, const Sensor& sensor);
// the paper's FC signal from a force: +1 no contact, -1 contact
double foot_contact_signal(double force_n, double threshold_n);

// infrared: 1 touching .. 0 at range or beyond
double infrared_reading(const World& world, const Sensor& sensor);

// ultrasonic: the nearest echo over the cone's rays; 1 near .. 0 at range or nothing
double ultrasonic_reading(const World& world, const Sensor& sensor);

// uniform noise of the given amplitude, result clamped into [lo, hi]
double add_noise(double value, double amplitude, double lo, double hi, Rng& rng);

}  // namespace amosclimb
