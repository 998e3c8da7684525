#pragma once
// mujoco's own settings: the scenario keys world.mujoco.* (src/world/mujoco/mujoco_keys.cpp).
namespace amosclimb {

// mujoco's friction cone
enum class FrictionCone {
  kPyramidal,  // four edges at mu along the contact frame's axes, mu / sqrt 2 between them
  kElliptic,   // the coulomb circle, as ode's coulomb solve holds it
};

// the mass through which ode's spring and damper per point become mujoco's acceleration-law
// solref
enum class SpringMass {
  kFootShare,   // every pair: the weight one foot carries (total / 6), same frequency and damping
  kBody,        // every pair: its robot body's effective mass, the same N/m and N s/m as ode
  kBodyShells,  // the feet by the foot share, every other shape by its body's effective mass
};

struct MujocoConfig {
  // its own step at most, dt in equal substeps [s]; the 12-13 cm rates converge at 0.5 ms
  double substep = 0.0005;
  // the coulomb circle held without the soft constraint's creep (the law ode's coulomb holds)
  int noslip_iterations = 10;  // its noslip solver's iterations, 0 off [-]
  FrictionCone cone = FrictionCone::kElliptic;
  SpringMass spring_mass = SpringMass::kFootShare;
};

const char* to_string(FrictionCone c);
const char* to_string(SpringMass s);

}  // namespace amosclimb
