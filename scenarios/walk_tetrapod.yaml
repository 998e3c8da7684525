# tetrapod gait (mi 0.14) on flat ground
name: walk_tetrapod
duration: 30.0
world:
  dt: 0.01
  ode: {step: worldstep}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: tetrapod
