# is the noslip pass converged at 10 iterations? MuJoCo with the elliptic cone at 13 cm, the
# paper sweep randomisation, 5 to 40 iterations (README "Two engines")
name: mujoco_noslip
scenario: ../scenarios/step_13cm.yaml
heights: [0.13]
set: [world.engine=mujoco, world.mujoco.cone=elliptic]
vary:
  variant:
    - {name: elliptic_noslip_5, set: [world.mujoco.noslip_iterations=5]}
    - {name: elliptic_noslip_10, set: [world.mujoco.noslip_iterations=10]}
    - {name: elliptic_noslip_20, set: [world.mujoco.noslip_iterations=20]}
    - {name: elliptic_noslip_40, set: [world.mujoco.noslip_iterations=40]}
trials: 10
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
