# amos ii holds its standing posture on flat ground for 10 s
name: stand
duration: 10.0
world:
  dt: 0.01
  ode: {step: worldstep}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: stand
