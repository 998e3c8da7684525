# the paper's measured numbers (Goldschmidt, Hesse, Woergoetter, Manoonpong, IROS 2012), as data.
# plots and tables show "paper" only at these points: the paper measured nothing else.
label: "Goldschmidt et al. 2012"
source: "section V (success rates) and section VI (other robots, from their videos)"
# section V: wave gait, 20 trials per height, AMOS II succeeded in every trial
climbing:
  - {height_m: 0.09, successes: 20, trials: 20}
  - {height_m: 0.10, successes: 20, trials: 20}
  - {height_m: 0.11, successes: 20, trials: 20}
  - {height_m: 0.12, successes: 20, trials: 20}
  - {height_m: 0.13, successes: 20, trials: 20}
# section VI: highest obstacle negotiated, in units of the robot's leg length
robots:
  - {name: "AMOS II (paper, 13 cm)", height_per_leg_length: 0.75}
  - {name: "Gregor I [7]", height_per_leg_length: 0.65}
  - {name: "Scorpion IV [3]", height_per_leg_length: 0.55}
  - {name: "quadruped of Lee et al. [23]", height_per_leg_length: 0.40}
