# tripod gait (mi 0.18) on flat ground
name: walk_tripod
duration: 30.0
world:
  dt: 0.01
  ode: {step: worldstep}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: tripod
