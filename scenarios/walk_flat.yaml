# wave gait on flat ground for 60 s under the neural locomotion control
name: walk_flat
duration: 60.0
world:
  dt: 0.01
  ode: {step: worldstep}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
