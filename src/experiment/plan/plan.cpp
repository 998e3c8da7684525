// expands an experiment into cells and trials; every draw comes from the trial's own seed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "amosclimb/experiment/experiment.hpp"

namespace amosclimb {
namespace {

// the last component of a dotted key
std::string last_component(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// characters that are safe in a file name; the rest become '-'
std::string file_safe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '_';
    out += ok ? c : '-';
  }
  return out;
}

std::string height_label(const std::string& value) {
  const double h = std::strtod(value.c_str(), nullptr);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", h);
  if (std::strtod(buf, nullptr) != h) return "h" + value;  // finer than a millimetre
  return std::string("h") + buf;
}

// the label of one factor's value in trial ids
std::string value_label(const Experiment& e, const std::string& key, const std::string& value) {
  if (key == kHeightKey) return height_label(value);
  if (key == kVariantKey) return file_safe(value);
  std::string name = last_component(key);
  for (const auto& f : e.factors) {
    if (f.key != key && last_component(f.key) == name) name = key;  // ambiguous: full path
  }
  std::replace(name.begin(), name.end(), '.', '-');
  return file_safe(name + value);
}

const Factor* find_factor(const Experiment& e, const std::string& key) {
  for (const auto& f : e.factors) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

}  // namespace

std::string number_text(double v) {
  char buf[40];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);  // whole numbers without an exponent
    return std::string(buf) == "-0" ? "0" : buf;
  }
  // %g drops trailing zeros: 15 digits already give 0.13 as "0.13"
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string canonical_value(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const bool is_number = !text.empty() && end && *end == '\0' && std::isfinite(v) &&
                         text.find_first_of("xX") == std::string::npos;
  return is_number ? number_text(v) : text;
}

Cell make_cell(const Experiment& e, const Values& values) {
  Cell c;
  c.values = values;
  c.scenario = e.scenario;
  std::string canonical;
  for (const auto& [key, value] : values) {
    canonical += key + "=" + value + ";";
    c.label += (c.label.empty() ? "" : "_") + value_label(e, key, value);
    const Factor* f = find_factor(e, key);
    if (key == kVariantKey && f) {
      const auto it = std::find(f->values.begin(), f->values.end(), value);
      if (it != f->values.end()) {
        const size_t i = static_cast<size_t>(it - f->values.begin());
        c.overrides.insert(c.overrides.end(), f->sets[i].begin(), f->sets[i].end());
        if (i < f->scenarios.size() && !f->scenarios[i].empty()) c.scenario = f->scenarios[i];
      }
    } else {
      c.overrides.push_back(key + "=" + value);
    }
  }
  c.key = text_hash(canonical);
  return c;
}

std::vector<Cell> expand_cells(const Experiment& e) {
  std::vector<Values> rows{{}};
  for (const auto& f : e.factors) {
    std::vector<Values> next;
    for (const auto& row : rows) {
      for (const auto& v : f.values) {
        Values r = row;
        r.emplace_back(f.key, v);
        next.push_back(r);
      }
    }
    rows = next;
  }
  std::vector<Cell> cells;
  for (const auto& r : rows) cells.push_back(make_cell(e, r));
  return cells;
}

std::string draw(const Distribution& d, Rng& rng) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
      if (d.hi <= d.lo) return number_text(d.lo);
      return number_text(std::uniform_real_distribution<double>(d.lo, d.hi)(rng));
    case Distribution::Kind::kNormal: {
      const double x = d.sd > 0 ? std::normal_distribution<double>(d.mean, d.sd)(rng) : d.mean;
      return number_text(std::clamp(x, d.lo, d.hi));
    }
    case Distribution::Kind::kChoice: {
      std::uniform_int_distribution<size_t> pick(0, d.choices.size() - 1);
      return d.choices[pick(rng)];
    }
  }
  return "";
}

std::string TrialSpec::id() const {
  char buf[16];
  std::snprintf(buf, sizeof buf, "t%03d", trial);
  return cell.label.empty() ? buf : cell.label + "_" + buf;
}

TrialSpec make_trial(const Experiment& e, const Cell& cell, int trial, int index) {
  TrialSpec s;
  s.index = index;
  s.cell = cell;
  s.trial = trial;
  s.seed = trial_seed(e.seed, cell.key, trial);
  s.overrides = e.overrides;
  s.overrides.insert(s.overrides.end(), cell.overrides.begin(), cell.overrides.end());
  // each key draws from its own stream: adding a randomised key never changes the others
  for (const auto& k : e.randomize.keys) {
    Rng rng(mix_seed(s.seed, text_hash(k.key)));
    const std::string v = draw(k.dist, rng);
    s.drawn.emplace_back(k.key, v);
    s.overrides.push_back(k.key + "=" + v);
  }
  return s;
}

std::vector<TrialSpec> expand_trials(const Experiment& e) {
  std::vector<TrialSpec> specs;
  int index = 0;
  for (const auto& cell : expand_cells(e)) {
    for (int t = 0; t < e.trials; ++t) specs.push_back(make_trial(e, cell, t, index++));
  }
  return specs;
}

}  // namespace amosclimb
