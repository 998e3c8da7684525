#pragma once
// the highest step the robot climbs: an adaptive search over height that fits a logistic
// success curve p(h) = 1 / (1 + exp(-(b0 + b1 (h - centre) / 1 cm))) by penalised maximum
// likelihood and puts each next batch of trials at the current estimates of the target heights.
#include <functional>
#include <optional>
#include <vector>

#include "amosclimb/experiment/experiment.hpp"
#include "amosclimb/experiment/stats.hpp"

namespace amosclimb {

struct HeightCount {
  double height_m = 0.0;
  int successes = 0;
  int trials = 0;
};

struct LogisticFit {
  bool valid = false;  // a falling curve was found (b1 < 0)
  double centre_m = 0.0;
  double b0 = 0.0, b1 = 0.0;                     // logit at the centre; per cm
  double cov00 = 0.0, cov01 = 0.0, cov11 = 0.0;  // of (b0, b1)
  double loglik = 0.0;                           // penalised, at the maximum
  std::vector<HeightCount> counts;               // the data it was fitted to
};

struct HeightEstimate {
  double target = 0.5;  // success rate
  double height_m = 0.0;
  Interval interval;  // 95 %, profile likelihood [m]
};

LogisticFit fit_logistic(const std::vector<HeightCount>& counts);
// the height where the fitted rate is `target`, with its 95 % profile-likelihood interval
// (the heights x whose best curve through (x, target) is within chi2(1, 0.95) / 2 of the best)
std::optional<HeightEstimate> height_at(const LogisticFit& fit, double target);

struct LimitResult {
  LogisticFit fit;
  std::vector<HeightEstimate> estimates;  // one per target, when the fit is valid
  std::vector<HeightCount> counts;        // by height
  int trials = 0;
  int rounds = 0;
  bool converged = false;  // h50 within the precision before the budget ran out
  std::string note;        // why the search stopped
  double lo_m = 0.0, hi_m = 0.0;  // the searched range [m]
};

// runs a batch of trials at the given heights; returns whether each one succeeded
using BatchRunner = std::function<std::vector<bool>(const std::vector<double>& heights)>;

LimitResult search_limit(const LimitConfig& config, const std::vector<double>& targets,
                         const BatchRunner& run);

}  // namespace amosclimb
