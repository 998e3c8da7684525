# an 8 cm wide, 10 cm deep trench across the path: amos ii starts on the near platform
name: gap_08cm
duration: 180.0
world:
  dt: 0.01
  ode: {step: worldstep}
  terrain:
    - {type: gap, width: 0.08, depth: 0.10, distance: 0.75, before: 1.5, after: 1.5}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
outcome:
  goal: {x_min: 0.88}   # 5 cm beyond the far edge (x 0.83)
