# amosclimb bench: the robustness subset at 13 cm, one factor at a time around the nominal model
# (the full study is experiments/robustness.yaml); the paper sweep's randomisation.
name: bench_robustness
scenario: ../../scenarios/step_13cm.yaml
vary:
  variant:
    # rubber feet on the ground and on the step (nominal 1.0 and 1.5)
    - {name: foot_mu_0.7, set: [world.contact.friction=0.7, world.step_obstacle.friction=0.7]}
    # every link's mass (nominal 4.2 kg)
    - {name: mass_x1.15, set: [scale.mass=1.15]}
    # servo stall torque 2.4 N m, Table I's lower bound (nominal 2.9 N m)
    - {name: stall_2.4Nm, set: [scale.effort=0.827586]}
    # infrared range of Table I's sensor, 6 mm (nominal: the public simulator's 1.3 cm)
    - {name: ir_6mm, set: [sensors.ir_range_m=0.006]}
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
