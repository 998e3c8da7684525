# 2 m x 2 m of seeded rough ground, bumps up to 2 cm every 20 cm, from x 0.5; the goal is on it
name: rough_2cm
duration: 240.0
world:
  dt: 0.01
  ode: {step: worldstep}
  terrain:
    - {type: rough, amplitude: 0.02, wavelength: 0.2, seed: 1, size: [2.0, 2.0], distance: 0.5}
robot:
  urdf: ../models/amos2/amos2.urdf
controller:
  type: climbing
  gait: wave
outcome:
  goal: {x_min: 1.50}   # 1 m into the rough ground
