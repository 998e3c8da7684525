# expected success rates of experiments/paper_sweep.yaml (measured with friction held to
# coulomb and the bjc settings re-chosen in README "How robust is the result": 20/20, 20/20,
# 20/20, 19/20, 19/20 at 9-13 cm; the paper reports 20/20 at each, see
# references/goldschmidt2012.yaml). `amosclimb check` fails a height with significantly fewer
# successes than these rates give: a one-sided binomial test, P(X <= k | n, rate) < level.
# at rate 0.95 and level 0.01, 15 or fewer of 20 fail (P(X <= 15) = 0.0026), 16 pass (0.016).
level: 0.01
heights:
  - {height_m: 0.09, rate: 0.95}
  - {height_m: 0.10, rate: 0.95}
  - {height_m: 0.11, rate: 0.95}
  - {height_m: 0.12, rate: 0.95}
  - {height_m: 0.13, rate: 0.95}
