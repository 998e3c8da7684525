# is the remaining 13 cm gap MuJoCo's contact spring being per unit of effective mass? the
# same trials with ode's spring per metre on every pair or on the shells only (README "Two
# engines"). a measurement of a candidate cause, not a tuning: the default stays foot_share.
name: mujoco_spring_mass
scenario: ../scenarios/step_13cm.yaml
heights: [0.12, 0.13]
set: [world.engine=mujoco]
vary:
  variant:
    - {name: foot_share}
    - {name: body, set: [world.mujoco.spring_mass=body]}
    - {name: body_shells, set: [world.mujoco.spring_mass=body_shells]}
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
