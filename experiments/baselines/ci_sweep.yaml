# the rates the reduced ci sweep (experiments/ci_sweep.yaml: 9 and 13 cm x 5) is held to.
# one-sided binomial test at level 0.05: with 5 trials and rate 0.95, 3 or fewer successes
# fail (P(X <= 3) = 0.023), 4 pass (P(X <= 4) = 0.23). a true rate of 60 % fails with
# probability 0.66, of 40 % with 0.91: a coarse guard, meant to catch a broken controller
# on every change; the full paper sweep with its baseline is the fine one.
level: 0.05
heights:
  - {height_m: 0.09, rate: 0.95}
  - {height_m: 0.13, rate: 0.95}
