# expected success rates of experiments/paper_sweep.yaml (measured: 20/20 at every height; an
# earlier build 19/20 at 13 cm); `amosclimb check` fails a height with significantly fewer
# successes than these rates give: a one-sided binomial test, P(X <= k | n, rate) < level
level: 0.01
heights:
  - {height_m: 0.09, rate: 0.95}
  - {height_m: 0.10, rate: 0.95}
  - {height_m: 0.11, rate: 0.95}
  - {height_m: 0.12, rate: 0.95}
  - {height_m: 0.13, rate: 0.90}
