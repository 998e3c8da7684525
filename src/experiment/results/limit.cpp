#include "amosclimb/experiment/limit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace amosclimb {
namespace {

constexpr double kUnit = 0.01;     // the fit's height unit [m]
constexpr double kPriorB0 = 10.0;  // prior sd of the logit at the centre
constexpr double kPriorB1 = 5.0;   // prior sd of the slope [1/cm]: keeps separation finite

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// penalised log-likelihood of the curve logit p = b0 + b1 x, x in cm from the centre
double loglik(const std::vector<HeightCount>& counts, double centre, double b0, double b1) {
  double l = -0.5 * (b0 * b0 / (kPriorB0 * kPriorB0) + b1 * b1 / (kPriorB1 * kPriorB1));
  for (const auto& c : counts) {
    const double eta = b0 + b1 * (c.height_m - centre) / kUnit;
    // log sigmoid(eta) and log sigmoid(-eta), stable for large |eta|
    const double log_p = -std::log1p(std::exp(-std::abs(eta))) + std::min(0.0, eta);
    const double log_q = -std::log1p(std::exp(-std::abs(eta))) + std::min(0.0, -eta);
    l += c.successes * log_p + (c.trials - c.successes) * log_q;
  }
  return l;
}

// the best log-likelihood among curves through (x, logit): b0 = logit - b1 x, over b1 < 0
double profile(const std::vector<HeightCount>& counts, double centre, double x, double logit) {
  // golden-section search on b1 (the penalised log-likelihood is concave in it)
  double lo = -60.0, hi = -1e-6;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  const auto f = [&](double b1) { return loglik(counts, centre, logit - b1 * x, b1); };
  double fa = f(a), fb = f(b);
  for (int i = 0; i < 50; ++i) {
    if (fa < fb) {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = f(b);
    } else {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = f(a);
    }
  }
  return std::max(fa, fb);
}

// where the profile drops by the 95 % threshold, walking from x in steps of dx [cm]
double interval_end(const LogisticFit& f, double x, double logit, double dx) {
  constexpr double kDrop = 1.920729410347062;  // chi2(1, 0.95) / 2
  const auto inside = [&](double at) {
    return f.loglik - profile(f.counts, f.centre_m, at, logit) <= kDrop;
  };
  double in = x, out = x + dx;
  while (inside(out) && std::abs(out - x) < 50) {  // doubling steps, then bisection
    in = out;
    out = x + 2 * (out - x);
  }
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (in + out);
    (inside(mid) ? in : out) = mid;
  }
  return 0.5 * (in + out);
}

double snap_mm(double h) {
  return std::round(h * 1000.0) / 1000.0;
}

// heights spread evenly over the range, snapped to millimetres
std::vector<double> spread(const LimitConfig& c, int n) {
  std::vector<double> h;
  for (int i = 0; i < n; ++i) h.push_back(snap_mm(c.lo_m + (c.hi_m - c.lo_m) * i / (n - 1)));
  return h;
}

void add_outcomes(std::map<long, HeightCount>& by_mm, const std::vector<double>& heights,
                  const std::vector<bool>& ok) {
  for (size_t i = 0; i < heights.size(); ++i) {
    HeightCount& c = by_mm[std::lround(heights[i] * 1000)];
    c.height_m = heights[i];
    ++c.trials;
    if (ok[i]) ++c.successes;
  }
}

// the data hold a success and a failure: only then does the curve rest on more than its prior
bool both_outcomes(const std::vector<HeightCount>& counts) {
  int successes = 0, failures = 0;
  for (const auto& c : counts) {
    successes += c.successes;
    failures += c.trials - c.successes;
  }
  return successes > 0 && failures > 0;
}

std::vector<HeightCount> as_list(const std::map<long, HeightCount>& by_mm) {
  std::vector<HeightCount> out;
  for (const auto& kv : by_mm) out.push_back(kv.second);
  return out;
}

}  // namespace

LogisticFit fit_logistic(const std::vector<HeightCount>& counts) {
  LogisticFit f;
  double n = 0, sum = 0;
  for (const auto& c : counts) {
    n += c.trials;
    sum += c.trials * c.height_m;
  }
  if (n == 0) return f;
  f.centre_m = sum / n;
  // newton steps on the penalised log-likelihood (gaussian priors keep the hessian definite)
  double b0 = 0.0, b1 = 0.0;
  double h00 = 0, h01 = 0, h11 = 0;
  for (int iter = 0; iter < 100; ++iter) {
    double g0 = -b0 / (kPriorB0 * kPriorB0), g1 = -b1 / (kPriorB1 * kPriorB1);
    h00 = 1 / (kPriorB0 * kPriorB0);
    h01 = 0;
    h11 = 1 / (kPriorB1 * kPriorB1);
    for (const auto& c : counts) {
      const double x = (c.height_m - f.centre_m) / kUnit;
      const double p = sigmoid(b0 + b1 * x), w = c.trials * p * (1 - p);
      g0 += c.successes - c.trials * p;
      g1 += (c.successes - c.trials * p) * x;
      h00 += w;
      h01 += w * x;
      h11 += w * x * x;
    }
    const double det = h00 * h11 - h01 * h01;
    const double d0 = (h11 * g0 - h01 * g1) / det, d1 = (h00 * g1 - h01 * g0) / det;
    b0 += d0;
    b1 += d1;
    if (std::abs(d0) + std::abs(d1) < 1e-10) break;
  }
  const double det = h00 * h11 - h01 * h01;
  f.b0 = b0;
  f.b1 = b1;
  f.cov00 = h11 / det;
  f.cov01 = -h01 / det;
  f.cov11 = h00 / det;
  f.valid = std::isfinite(b0) && std::isfinite(b1) && b1 < 0;
  f.loglik = loglik(counts, f.centre_m, b0, b1);
  f.counts = counts;
  return f;
}

std::optional<HeightEstimate> height_at(const LogisticFit& f, double target) {
  if (!f.valid) return std::nullopt;
  const double logit = std::log(target / (1 - target));
  const double x = (logit - f.b0) / f.b1;
  HeightEstimate e;
  e.target = target;
  e.height_m = f.centre_m + x * kUnit;
  e.interval = {f.centre_m + interval_end(f, x, logit, -0.05) * kUnit,
                f.centre_m + interval_end(f, x, logit, 0.05) * kUnit};
  return e;
}

LimitResult search_limit(const LimitConfig& config, const std::vector<double>& targets,
                         const BatchRunner& run) {
  LimitResult r;
  r.lo_m = config.lo_m;
  r.hi_m = config.hi_m;
  std::map<long, HeightCount> by_mm;
  std::vector<double> heights = spread(config, config.batch);
  while (true) {
    add_outcomes(by_mm, heights, run(heights));
    r.trials += static_cast<int>(heights.size());
    ++r.rounds;
    r.counts = as_list(by_mm);
    r.fit = fit_logistic(r.counts);
    r.estimates.clear();
    for (double t : targets) {
      if (auto e = height_at(r.fit, t)) r.estimates.push_back(*e);
    }
    const auto h50 = height_at(r.fit, 0.5);
    if (h50 && r.trials >= config.min_trials && both_outcomes(r.counts) &&
        h50->height_m >= config.lo_m && h50->height_m <= config.hi_m &&
        (h50->interval.hi - h50->interval.lo) / 2 <= config.precision_m) {
      r.converged = true;
      r.note = "h50 within +-" + number_text(config.precision_m * 100) + " cm";
      return r;
    }
    if (r.trials + config.batch > config.max_trials) {
      r.note = "trial budget spent";
      return r;
    }
    // next: the batch split over the targets' current estimates (the range while none fits)
    heights.clear();
    if (r.estimates.empty()) {
      heights = spread(config, config.batch);
      continue;
    }
    for (int i = 0; i < config.batch; ++i) {
      const auto& e = r.estimates[i % r.estimates.size()];
      heights.push_back(snap_mm(std::clamp(e.height_m, config.lo_m, config.hi_m)));
    }
  }
}

}  // namespace amosclimb
