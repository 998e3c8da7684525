# experiments/terrain.yaml in mujoco: stairs, the gap, the ramp and rough ground (an hfield),
# 20 randomised trials each, each variant on its own scenario file. its trials draw the same
# values as terrain.yaml's (same seed, same cells), so `amosclimb compare` pairs them
name: terrain_mujoco
scenario: ../scenarios/stairs_3x08cm.yaml
vary:
  variant:
    - {name: stairs_3x08cm}
    - {name: gap_08cm, scenario: ../scenarios/gap_08cm.yaml}
    - {name: ramp_15deg, scenario: ../scenarios/ramp_15deg.yaml}
    - {name: rough_2cm, scenario: ../scenarios/rough_2cm.yaml}
trials: 20
set: ["world.engine=mujoco"]
seed: 2012
randomize:
  start_distance_m: 0.03   # start shifted along x by up to +-3 cm
  lateral_offset_m: 0.03   # and sideways by up to +-3 cm
  yaw_deg: 3.0             # heading within +-3 deg
  cpg_phase: true          # cpg starts at a random phase
  sensor_noise: 0.02       # uniform noise on every sensor channel (public sim amplitude)
