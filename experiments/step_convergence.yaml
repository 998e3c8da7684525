# is each engine's answer converged in its step size? the paper sweep's randomised trials at
# 12 and 13 cm, ode at 10 / 5 / 2.5 ms and mujoco at 2 / 1 / 0.5 ms substeps; the controller
# stays at 20 Hz throughout (README "Two engines")
name: step_convergence
scenario: ../scenarios/step_13cm.yaml
heights: [0.12, 0.13]
vary:
  variant:
    - {name: ode_10ms}
    - {name: ode_5ms, set: [world.dt=0.005]}
    - {name: ode_2.5ms, set: [world.dt=0.0025]}
    - {name: mujoco_2ms, set: [world.engine=mujoco, world.mujoco.substep=0.002]}
    - {name: mujoco_1ms, set: [world.engine=mujoco, world.mujoco.substep=0.001]}
    - {name: mujoco_0.5ms, set: [world.engine=mujoco, world.mujoco.substep=0.0005]}
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
