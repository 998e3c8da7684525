# the reduced sweep the test suite runs through `amosclimb check` on every change:
# the paper sweep's lowest and highest step, 5 trials each
name: ci_sweep
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.13]
trials: 5
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
