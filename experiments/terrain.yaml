# beyond one step (issue 14): stairs, a gap, a ramp and rough ground, 20 randomised trials
# each with the full reactive control and the paper sweep's randomisation. each variant runs
# its own scenario file, with its terrain, goal and duration
name: terrain
scenario: ../scenarios/stairs_3x08cm.yaml
vary:
  variant:
    - {name: stairs_3x08cm}
    - {name: gap_08cm, scenario: ../scenarios/gap_08cm.yaml}
    - {name: ramp_15deg, scenario: ../scenarios/ramp_15deg.yaml}
    - {name: rough_2cm, scenario: ../scenarios/rough_2cm.yaml}
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03   # start shifted along x by up to +-3 cm
  lateral_offset_m: 0.03   # and sideways by up to +-3 cm
  yaw_deg: 3.0             # heading within +-3 deg
  cpg_phase: true          # cpg starts at a random phase
  sensor_noise: 0.02       # uniform noise on every sensor channel (public sim amplitude)
