#pragma once
// plain world settings with their units; defaults are the measured-stable ones (README).
#include <string>
#include <vector>

#include "amosclimb/core/vec.hpp"

namespace amosclimb {

enum class StepMethod { kWorldStep, kQuickStep };

// which physics engine steps the world (README "Two engines")
enum class Engine { kOde, kMujoco };

// how ode bounds contact friction (README "Friction that holds the cone")
enum class FrictionSolve {
  kCoulomb,  // every contact's friction within mu x its own final normal force (re-solved)
  kLcp,      // ode's dantzig bounds as they fall: mu x the normal force found mid-pivot
};

// mujoco's friction cone (README "Two engines")
enum class FrictionCone {
  kPyramidal,  // four edges at mu along the contact frame's axes, mu / sqrt 2 between them
  kElliptic,   // the coulomb circle, as ode's coulomb solve holds it
};

// mujoco only: the mass through which ode's spring and damper per point become mujoco's
// acceleration-law solref (README "Two engines")
enum class SpringMass {
  kFootShare,   // every pair: the weight one foot carries (total / 6), same frequency and damping
  kBody,        // every pair: its robot body's effective mass, the same N/m and N s/m as ode
  kBodyShells,  // the feet by the foot share, every other shape by its body's effective mass
};

struct ContactConfig {
  double friction = 1.0;        // coulomb mu of the rubber feet on the ground [-]
  double body_friction = 0.35;  // mu cap for the smooth trunk and leg shells on anything [-]
  double stiffness = 20000.0;   // contact spring per contact point [N/m]
  double damping = 200.0;       // contact damper per contact point [N s/m]
  int max_points = 4;           // contact points per geom pair
  FrictionSolve solve = FrictionSolve::kCoulomb;
  int solve_passes = 8;  // coulomb: at most this many solves of one step [-]
  // mujoco only: the coulomb circle held without the soft constraint's creep, the law ode's
  // coulomb solve holds (README "Two engines")
  int noslip_iterations = 10;  // its noslip solver's iterations, 0 off [-]
  FrictionCone cone = FrictionCone::kElliptic;
  SpringMass spring_mass = SpringMass::kFootShare;
};

struct WorldConfig {
  Engine engine = Engine::kOde;
  double dt = 0.01;  // physics step [s]
  // mujoco only: its own step at most, dt in equal substeps [s]; the 12-13 cm rates converge
  // at 0.5 ms, coarser steps climb fewer 13 cm steps (README "Two engines")
  double mujoco_substep = 0.0005;
  StepMethod step = StepMethod::kWorldStep;
  int quickstep_iterations = 20;
  Vec3 gravity = Vec3(0, 0, -9.81);  // [m/s^2]
  double erp = 0.2;                  // joint error reduction per step [-]
  double cfm = 1e-6;                 // joint constraint force mixing [-]
  ContactConfig contact;
  double mass_scale =
      1.0;  // every link's mass and inertia times this [-] (scenario key scale.mass)
};

// a solid box in the world (the steps, walls and terrain boxes of a scenario)
struct BoxObstacle {
  std::string name = "box";
  Vec3 size = Vec3(0.1, 0.1, 0.1);   // full extents [m]
  Vec3 center = Vec3(0.5, 0, 0.05);  // [m]
  Quat rotation = Quat::Identity();  // box frame in the world
  double friction = 1.5;             // mu against the robot [-]
};

// a solid grid of heights (rough ground): solid from its surface down to below the ground
struct Heightfield {
  std::string name = "rough";
  Vec3 origin = Vec3::Zero();   // world position of sample (0, 0) at height 0 [m]
  double cell_m = 0.02;         // sample spacing along x and y [m]
  int nx = 0;                   // samples along x, at least 2
  int ny = 0;                   // samples along y, at least 2
  std::vector<double> heights;  // nx * ny, heights[iy * nx + ix] above origin.z [m]
  double friction = 1.5;        // mu against the robot [-]
};

// which servo law drives the joints
enum class ServoModel {
  kTorqueSpeed,  // dc motor: torque falls linearly from stall at rest to zero at no-load speed
  kIdeal,        // the old velocity motor: full effort at any speed (a stronger variant)
};

// position servo: velocity command v = gain * (target - angle), within the joint's no-load
// speed and never past the target in a step; torque within min(stall, holding + stiffness *
// |error|) (compliant near the target). torque_speed adds the motor line: the torque is
// stall / no_load * (v - omega), so when driving it never exceeds stall * (1 - |omega| / no_load);
// braking stays within the stall torque. stall = urdf effort, no_load = urdf velocity.
struct ServoConfig {
  ServoModel model = ServoModel::kTorqueSpeed;
  double gain = 100.0;  // velocity per position error [1/s]
  double stiffness =
      60.0;  // torque per position error [N m/rad] (2.9 N m at 2.8 deg); 0 = full effort
  double holding = 0.2;       // torque available at zero error [N m]
  double effort_scale = 1.0;  // every joint's stall torque = urdf effort times this [-]
};

const char* to_string(StepMethod m);
const char* to_string(Engine e);
const char* to_string(ServoModel m);
const char* to_string(FrictionSolve f);
const char* to_string(FrictionCone c);
const char* to_string(SpringMass s);

}  // namespace amosclimb
