# a solid step 13 cm high, 3 m wide and 1.2 m deep; amos ii starts beyond us range facing it
name: step_13cm
duration: 120.0
world:
  dt: 0.01
  ode: {step: worldstep}
  step_obstacle:
    height: 0.13
    distance: 0.75
    width: 3.0
    depth: 1.2
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
