# the flat walk's heading in both engines, at three ode step sizes and with ode's three
# friction solves: 12 starts at random
# gait phases with sensor noise per variant (a variant is part of the cell, so it draws its own
# starts: the variants compare as groups, not trial by trial; docs/studies/walk_heading.md)
name: walk_heading
scenario: ../scenarios/walk_flat.yaml
trials: 12
seed: 2012
vary:
  variant:
    - {name: ode_10ms}
    - {name: ode_5ms, set: [world.dt=0.005]}
    - {name: ode_2ms, set: [world.dt=0.002]}
    - {name: ode_lcp, set: [world.ode.friction_solve=lcp]}
    - {name: ode_circle, set: [world.ode.friction_solve=circle]}
    - {name: mujoco, set: [world.engine=mujoco]}
randomize:
  cpg_phase: true
  sensor_noise: 0.02
