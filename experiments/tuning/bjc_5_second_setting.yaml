# bjc re-choice, probe 5: threshold 0.9 plus a second open setting, in the nominal and the
# three hard cells at 13 cm x 5 trials. the chosen pair is hd30 (swing +-30 deg).
name: bjc_5_second_setting
scenario: ../../scenarios/step_13cm.yaml
heights: [0.13]
vary:
  variant:
    - {name: ug1_nom, set: [controller.bjc.up_gain=1.0, controller.bjc.search_threshold=0.9]}
    - {name: ug1_mu08, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.bjc.up_gain=1.0, controller.bjc.search_threshold=0.9]}
    - {name: ug1_shell02, set: [world.contact.body_friction=0.2, controller.bjc.up_gain=1.0, controller.bjc.search_threshold=0.9]}
    - {name: ug1_stall24, set: [scale.effort=0.827586, controller.bjc.up_gain=1.0, controller.bjc.search_threshold=0.9]}
    - {name: hd30_nom, set: [controller.motors.bj.half_deg=30, controller.bjc.search_threshold=0.9]}
    - {name: hd30_mu08, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.motors.bj.half_deg=30, controller.bjc.search_threshold=0.9]}
    - {name: hd30_shell02, set: [world.contact.body_friction=0.2, controller.motors.bj.half_deg=30, controller.bjc.search_threshold=0.9]}
    - {name: hd30_stall24, set: [scale.effort=0.827586, controller.motors.bj.half_deg=30, controller.bjc.search_threshold=0.9]}
    - {name: lk85_nom, set: [controller.bjc.leak=0.85, controller.bjc.search_threshold=0.9]}
    - {name: lk85_mu08, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.bjc.leak=0.85, controller.bjc.search_threshold=0.9]}
    - {name: lk85_shell02, set: [world.contact.body_friction=0.2, controller.bjc.leak=0.85, controller.bjc.search_threshold=0.9]}
    - {name: lk85_stall24, set: [scale.effort=0.827586, controller.bjc.leak=0.85, controller.bjc.search_threshold=0.9]}
    - {name: ng05_nom, set: [controller.bjc.normalise_gain=0.5, controller.bjc.search_threshold=0.9]}
    - {name: ng05_mu08, set: [world.contact.friction=0.8, world.step_obstacle.friction=0.8, controller.bjc.normalise_gain=0.5, controller.bjc.search_threshold=0.9]}
    - {name: ng05_shell02, set: [world.contact.body_friction=0.2, controller.bjc.normalise_gain=0.5, controller.bjc.search_threshold=0.9]}
    - {name: ng05_stall24, set: [scale.effort=0.827586, controller.bjc.normalise_gain=0.5, controller.bjc.search_threshold=0.9]}
trials: 5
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
