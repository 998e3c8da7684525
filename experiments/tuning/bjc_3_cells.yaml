# bjc re-choice, probe 3: search threshold 0.9 (swing +-45 deg) in every robustness cell at
# 13 cm x 6 trials.
name: bjc_3_cells
scenario: ../../scenarios/step_13cm.yaml
heights: [0.13]
vary:
  variant:
    - {name: nominal}
    # rubber feet on the ground and on the step together (nominal: 1.0 and 1.5)
    - {name: foot_mu_0.6, set: [world.contact.friction=0.6, world.step_obstacle.friction=0.6]}
    - {name: foot_mu_0.7, set: [world.contact.friction=0.7, world.step_obstacle.friction=0.7]}
    - {name: foot_mu_0.8, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8]}
    - {name: foot_mu_1.0, set: [world.contact.friction=1.0, world.step_obstacle.friction=1.0]}
    - {name: foot_mu_1.2, set: [world.contact.friction=1.2, world.step_obstacle.friction=1.2]}
    # trunk and leg shells (nominal 0.35)
    - {name: shell_mu_0.2, set: [world.contact.body_friction=0.2]}
    - {name: shell_mu_0.5, set: [world.contact.body_friction=0.5]}
    # every link's mass (nominal 4.2 kg)
    - {name: mass_x0.9, set: [scale.mass=0.9]}
    - {name: mass_x1.15, set: [scale.mass=1.15]}
    # servo stall torque 2.4 N m, Table I's lower bound (nominal 2.9 N m)
    - {name: stall_2.4Nm, set: [scale.effort=0.827586]}
    # contact stiffness (nominal 20000 N/m per point)
    - {name: stiffness_x0.5, set: [scale.contact_stiffness=0.5]}
    - {name: stiffness_x2, set: [scale.contact_stiffness=2]}
    # infrared range: Table I's sensor 6 mm, the public simulator's 1.3 cm, the old model's 3 cm
    - {name: ir_6mm, set: [sensors.ir_range_m=0.006]}
    - {name: ir_13mm, set: [sensors.ir_range_m=0.013]}
    - {name: ir_30mm, set: [sensors.ir_range_m=0.03]}
    # the worst corner of the target region at once
    - name: mu0.8_shell0.2_mass1.15_stall2.4
      set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8,
            world.contact.body_friction=0.2, scale.mass=1.15, scale.effort=0.827586]
trials: 6
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02

# the settings the probes started from (the defaults before the re-choice); a variant's own
# 'set' comes after these and overrides them.
set: [controller.motors.bj.half_deg=45, controller.bjc.search_threshold=0.9]
