# why MuJoCo missed 12 and 13 cm where ODE climbs (README "Two engines"): the MuJoCo paper-sweep
# randomisation with the friction law and one contact property changed at a time. a
# measurement of what the miss hangs on, not a tuning: "coulomb" is MuJoCo's default mapping
# (elliptic cone, noslip 10), "pyramid_soft" the mapping before it (pyramidal cone, noslip off).
name: mujoco_sensitivity
scenario: ../scenarios/step_13cm.yaml
heights: [0.12, 0.13]
set: [world.engine=mujoco]
vary:
  variant:
    - {name: coulomb}
    - {name: pyramid_soft, set: [world.mujoco.cone=pyramidal, world.mujoco.noslip_iterations=0]}
    - {name: pyramid_noslip, set: [world.mujoco.cone=pyramidal]}
    - {name: elliptic_soft, set: [world.mujoco.noslip_iterations=0]}
    # the old mapping with one contact property changed: shells near-frictionless (nominal
    # 0.35), rubber feet at 2.0 on ground and step (nominal 1.0 and 1.5), stiffer contacts
    - name: pyramid_soft_shell_mu_0.05
      set: [world.mujoco.cone=pyramidal, world.mujoco.noslip_iterations=0,
            world.contact.body_friction=0.05]
    - name: pyramid_soft_foot_mu_2.0
      set: [world.mujoco.cone=pyramidal, world.mujoco.noslip_iterations=0,
            world.contact.friction=2.0, world.step_obstacle.friction=2.0]
    - name: pyramid_noslip_foot_mu_2.0
      set: [world.mujoco.cone=pyramidal, world.contact.friction=2.0,
            world.step_obstacle.friction=2.0]
    - name: pyramid_soft_stiffness_x2
      set: [world.mujoco.cone=pyramidal, world.mujoco.noslip_iterations=0,
            scale.contact_stiffness=2]
trials: 10
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
