# bjc re-choice, probe 2: the search threshold around 0.9, 9-13 cm x 6 trials (swing +-45 deg).
name: bjc_2_threshold
scenario: ../../scenarios/step_13cm.yaml
heights: [0.09, 0.10, 0.11, 0.12, 0.13]
vary:
  variant:
    - {name: st085, set: [controller.bjc.search_threshold=0.85]}
    - {name: st09, set: [controller.bjc.search_threshold=0.9]}
    - {name: st095, set: [controller.bjc.search_threshold=0.95]}
trials: 6
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
# the settings the probes started from (the defaults before the re-choice); a variant's own
# 'set' comes after these and overrides them.
set: [controller.bjc.search_threshold=0.7, controller.motors.bj.half_deg=45]
