# three steps of 8 cm rise and 30 cm run, then a 1 m landing; the goal is on the landing
name: stairs_3x08cm
duration: 240.0
world:
  dt: 0.01
  ode: {step: worldstep}
  terrain:
    - {type: stairs, count: 3, rise: 0.08, run: 0.3, distance: 0.75, width: 3.0, top: 1.0}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
outcome:
  goal: {x_min: 1.40}   # 5 cm beyond the last riser (x 1.35)
