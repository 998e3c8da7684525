# the paper sweep under domain randomisation: every trial draws its own robot and surface
# around the nominal Table I model. compare it with the nominal sweep:
#   amosclimb compare out/paper_sweep out/randomised
name: randomised
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.10, 0.11, 0.12, 0.13]
trials: 20
seed: 2012
randomize:
  # the paper sweep's own start and sensor randomisation
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
  scale:
    mass: {normal: {mean: 1.0, sd: 0.05, lo: 0.9, hi: 1.1}}   # batteries, cables: +-10 %
    effort: {uniform: {lo: 0.83, hi: 1.0}}                    # Table I servo: 2.4-2.9 N m
    foot_friction: {uniform: {lo: 0.8, hi: 1.2}}              # rubber on the ground
    step_friction: {uniform: {lo: 0.8, hi: 1.2}}              # rubber on the step
    body_friction: {uniform: {lo: 0.8, hi: 1.2}}              # trunk and leg shells
    contact_stiffness: {uniform: {lo: 0.5, hi: 2.0}}          # soft to hard ground
    sensor_noise: {uniform: {lo: 0.5, hi: 1.5}}
  latency_steps: {choice: [0, 1]}                             # 0 or 50 ms sensor-to-servo delay
reference: references/goldschmidt2012.yaml
