# is mujoco at 0.5 ms converged? the same check at half that substep, 0.25 ms, at 12 and 13 cm
# (README "Two engines"; compare with step_convergence's mujoco_0.5ms cells)
name: mujoco_substep_fine
scenario: ../scenarios/step_13cm.yaml
heights: [0.12, 0.13]
set: [world.engine=mujoco]
vary:
  variant:
    - {name: mujoco_0.25ms, set: [world.mujoco.substep=0.00025]}
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
