# the reduced sweep the test suite runs through `amosclimb check` on every change
# (9 and 11 cm: with friction held to coulomb the default model does not climb 13 cm)
name: ci_sweep
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.11]
trials: 5
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
