# bjc re-choice, probe 4: the three cells probe 3 still failed, with threshold 0.9 against
# no bjc at all, 13 cm x 6 trials.
name: bjc_4_without_bjc
scenario: ../../scenarios/step_13cm.yaml
heights: [0.13]
vary:
  variant:
    - {name: mu08_st09, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.bjc.search_threshold=0.9]}
    - {name: shell02_st09, set: [world.contact.body_friction=0.2, controller.bjc.search_threshold=0.9]}
    - {name: stall24_st09, set: [scale.effort=0.827586, controller.bjc.search_threshold=0.9]}
    - {name: mu08_nobjc, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.bjc.enabled=false]}
    - {name: shell02_nobjc, set: [world.contact.body_friction=0.2, controller.bjc.enabled=false]}
    - {name: stall24_nobjc, set: [scale.effort=0.827586, controller.bjc.enabled=false]}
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
