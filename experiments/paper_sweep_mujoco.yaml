# the paper sweep in the second engine: the same 100 randomised trials (same seed), MuJoCo
# stepping the world; compare with `amosclimb compare out/paper_sweep out/paper_sweep_mujoco`
name: paper_sweep_mujoco
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.10, 0.11, 0.12, 0.13]
trials: 20
seed: 2012
set: [world.engine=mujoco]
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
reference: references/goldschmidt2012.yaml
