# a 15 deg slope over 60 cm (16 cm up), then a 1.5 m flat top; the goal is on the top
name: ramp_15deg
duration: 240.0
world:
  dt: 0.01
  ode: {step: worldstep}
  terrain:
    - {type: ramp, angle_deg: 15, length: 0.6, distance: 0.75, width: 3.0, top: 1.5}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
outcome:
  goal: {x_min: 1.40}   # 5 cm beyond the top edge (x 1.35)
