# bjc re-choice, probe 1: one open bjc setting changed at a time from the old defaults
# (search_threshold 0.7, backbone swing +-45 deg), 11-13 cm x 6 randomised trials.
name: bjc_1_candidates
scenario: ../../scenarios/step_13cm.yaml
heights: [0.11, 0.12, 0.13]
vary:
  variant:
    - {name: full}
    - {name: st09, set: [controller.bjc.search_threshold=0.9]}
    - {name: lp95, set: [controller.bjc.contact_lowpass=0.95]}
    - {name: half25, set: [controller.motors.bj.half_deg=25]}
    - {name: leak85, set: [controller.bjc.leak=0.85]}
    - {name: leak97, set: [controller.bjc.leak=0.97]}
    - {name: ng3, set: [controller.bjc.normalise_gain=3]}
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
