# the reduced sweep in the second engine: 9 and 10 cm x 5, checked on every change
# (experiments/baselines/ci_sweep_mujoco.yaml); 10 cm is mujoco's highest full-rate step
name: ci_sweep_mujoco
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.10]
trials: 5
seed: 2012
set: [world.engine=mujoco]
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
