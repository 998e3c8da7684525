# expected success rates of experiments/paper_sweep.yaml with friction held to coulomb
# (measured: 20/20, 20/20, 19/20, 1/20, 4/20 at 9-13 cm; the paper reports 20/20 at each,
# see references/goldschmidt2012.yaml). `amosclimb check` fails a height with significantly
# fewer successes than these rates give: a one-sided binomial test, P(X <= k | n, rate) < level.
# 12 and 13 cm are not guarded: at their measured rates (5 %, 20 %) no count of 20 could fail
# the test at this level. (with lcp friction, the old default, every height was 20/20.)
level: 0.01
heights:
  - {height_m: 0.09, rate: 0.95}
  - {height_m: 0.10, rate: 0.95}
  - {height_m: 0.11, rate: 0.90}
