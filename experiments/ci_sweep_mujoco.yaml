# the reduced sweep in the second engine: 9 and 13 cm x 5 as ode's, checked on every change
# (experiments/baselines/ci_sweep_mujoco.yaml); at its 0.5 ms substep mujoco climbs 13 cm
# 80/80 (README "Two engines"; at 2 ms this sweep stopped at 10 cm)
name: ci_sweep_mujoco
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.13]
trials: 5
seed: 2012
set: [world.engine=mujoco]
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
