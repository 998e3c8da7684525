# the rates the reduced mujoco sweep (experiments/ci_sweep_mujoco.yaml) is held to: the same
# one-sided binomial test as experiments/baselines/ci_sweep.yaml (4 of 5 pass, 3 fail)
level: 0.05
heights:
  - {height_m: 0.09, rate: 0.95}
  - {height_m: 0.13, rate: 0.95}
