# wave gait backwards: both vrn inputs -1
name: walk_backward
duration: 30.0
world:
  dt: 0.01
  ode: {step: worldstep}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
  steer_left: -1.0
  steer_right: -1.0
