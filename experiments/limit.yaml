# the Table I robot's highest step: `amosclimb limit experiments/limit.yaml` searches the height
# adaptively (a logistic fit, batches of 10 trials at the current h50 and h95 estimates) and
# reports h50 and h95 with 95 % intervals, in cm and in % of the leg length.
name: limit
scenario: ../scenarios/step_13cm.yaml
trials: 1
seed: 2012
# a higher step takes longer: 180 s leave a slow climb time to finish (the paper sweep's
# median at 13 cm is 90 s); a trial still climbing then ends as a timeout (not a success)
set: ["duration=180"]
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
limit:
  lo_m: 0.09
  hi_m: 0.21
  batch: 10
  min_trials: 60
  max_trials: 200
  precision_m: 0.005   # stop when h50 is known to +-0.5 cm (95 %)
reference: references/goldschmidt2012.yaml
