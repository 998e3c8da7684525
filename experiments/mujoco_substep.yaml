# mujoco's substep at 13 cm on trials of another seed than the step-convergence study's:
# is 1 ms converged against 0.5 ms? (README "Two engines")
name: mujoco_substep
scenario: ../scenarios/step_13cm.yaml
heights: [0.13]
set: [world.engine=mujoco]
vary:
  variant:
    - {name: mujoco_1ms, set: [world.mujoco.substep=0.001]}
    - {name: mujoco_0.5ms, set: [world.mujoco.substep=0.0005]}
trials: 40
seed: 2013
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
