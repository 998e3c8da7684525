# experiments/terrain.yaml in mujoco: stairs, the gap, the ramp and rough ground (an hfield),
# 20 randomised trials each. each variant
# carries its scenario's terrain, goal and duration (scenarios/stairs_3x08cm.yaml,
# gap_08cm.yaml, ramp_15deg.yaml, rough_2cm.yaml: keep the three in step); its trials draw the same values as
# terrain.yaml's (same seed, same cells), so `amosclimb compare` pairs them
name: terrain_mujoco
scenario: ../scenarios/stairs_3x08cm.yaml
vary:
  variant:
    - {name: stairs_3x08cm}
    - name: gap_08cm
      set:
        - "world.terrain=[{type: gap, width: 0.08, depth: 0.10, distance: 0.75, before: 1.5, after: 1.5}]"
        - "outcome.goal.x_min=0.88"
        - "duration=180"
    - name: ramp_15deg
      set:
        - "world.terrain=[{type: ramp, angle_deg: 15, length: 0.6, distance: 0.75, width: 3.0, top: 1.5}]"
        - "outcome.goal.x_min=1.40"
    - name: rough_2cm
      set:
        - "world.terrain=[{type: rough, amplitude: 0.02, wavelength: 0.2, seed: 1, size: [2.0, 2.0], distance: 0.5}]"
        - "outcome.goal.x_min=1.50"
trials: 20
set: ["world.engine=mujoco"]
seed: 2012
randomize:
  start_distance_m: 0.03   # start shifted along x by up to +-3 cm
  lateral_offset_m: 0.03   # and sideways by up to +-3 cm
  yaw_deg: 3.0             # heading within +-3 deg
  cpg_phase: true          # cpg starts at a random phase
  sensor_noise: 0.02       # uniform noise on every sensor channel (public sim amplitude)
