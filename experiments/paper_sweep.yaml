# the paper's experiment (section v): wave gait, 9-13 cm steps, 20 trials per height
name: paper_sweep
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.10, 0.11, 0.12, 0.13]
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03   # start shifted along x by up to +-3 cm
  lateral_offset_m: 0.03   # and sideways by up to +-3 cm
  yaw_deg: 3.0             # heading within +-3 deg
  cpg_phase: true          # cpg starts at a random phase
  sensor_noise: 0.02       # uniform noise on every sensor channel (public sim amplitude)
reference: references/goldschmidt2012.yaml   # the paper's 20/20 per height, shown beside ours
