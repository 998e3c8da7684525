# amosclimb bench: the highest step climbed (h50, h95), with a smaller budget than
# experiments/limit.yaml (40..80 trials instead of 60..200)
name: bench_limit
scenario: ../../scenarios/step_13cm.yaml
trials: 1
seed: 2012
set: ["duration=180"]
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
limit:
  lo_m: 0.05
  hi_m: 0.21
  batch: 10
  min_trials: 40
  max_trials: 80
  precision_m: 0.005
