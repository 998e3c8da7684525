# what MuJoCo's 13 cm climb still hangs on with the Coulomb circle held (its default mapping):
# one contact property changed at a time, 10 trials per cell (README "Two engines"). a
# measurement, not a tuning: the defaults stay as they are.
name: mujoco_sensitivity_coulomb
scenario: ../scenarios/step_13cm.yaml
heights: [0.13]
set: [world.engine=mujoco]
vary:
  variant:
    - {name: coulomb}
    # the trunk and leg shells (nominal 0.35): near-frictionless
    - {name: coulomb_shell_mu_0.05, set: [world.contact.body_friction=0.05]}
    # stiffer and softer contacts (nominal 20,000 N/m per point)
    - {name: coulomb_stiffness_x2, set: [scale.contact_stiffness=2]}
    - {name: coulomb_stiffness_x0.5, set: [scale.contact_stiffness=0.5]}
    # the rubber feet at 2.0 on ground and step (nominal 1.0 and 1.5)
    - {name: coulomb_foot_mu_2.0,
       set: [world.contact.friction=2.0, world.step_obstacle.friction=2.0]}
trials: 10
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
