// amosclimb sweep / merge / check: the batch runner, shard merging and the regression check.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/stats.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "commands.hpp"

namespace amosclimb::cli {
namespace {

struct SweepArgs {
  std::string experiment;
  std::string out;
  int jobs = 0;
  bool resume = false;
  std::string shard;
  int shard_count = 0;
  bool quiet = false;
};

// the success-rate plot beside the summary; a missing python or matplotlib only warns
void plot_summary(const std::string& dir) {
  const std::string script = std::string(AMOSCLIMB_SCRIPTS_DIR) + "/plot_sweep.py";
  if (!std::filesystem::exists(script)) return;
  // debian's python3-matplotlib belongs to /usr/bin/python3, which may not be first on the path
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " -c 'import matplotlib' >/dev/null 2>&1 && " + python + " '" +
                          script + "' '" + dir + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "note: no success-rate plot (needs python3-matplotlib)\n";
  } else {
    std::cout << "plot: " << dir << "/success_rate.png\n";
  }
}

void finish_summary(const std::vector<std::string>& dirs, const std::string& out,
                    const std::string& name) {
  const auto records = read_records(dirs);
  if (records.empty()) throw Error(located(dirs.front(), 0, "holds no trial records"));
  const std::string hash = records.front().config_hash;
  for (const auto& r : records) {
    if (r.config_hash != hash) {
      throw Error(located(
          r.id, 0,
          "was made with another configuration (hash " + r.config_hash + " vs " + hash + ")"));
    }
  }
  const SweepSummary s = summarize(records, name, hash);
  write_summary(s, out);
  std::cout << summary_table(s);
  std::cout << "summary: " << out << "/summary.json\n";
  plot_summary(out);
}

// the name a shard's own summary carries (the experiment may name itself other than its file)
std::string experiment_name(const std::string& dir) {
  const SweepMeta meta = read_sweep_meta(dir);
  if (std::filesystem::exists(dir + "/summary.json"))
    return read_summary(dir + "/summary.json").experiment;
  return std::filesystem::path(meta.experiment).stem().string();
}

// a merge of shards must hold every trial of the experiment
void check_complete(const std::vector<std::string>& dirs, const SweepMeta& meta) {
  const auto expected = expand_trials(load_experiment(meta.experiment));
  std::set<std::string> present;
  for (const auto& r : read_records(dirs)) present.insert(r.id);
  std::string missing;
  int count = 0;
  for (const auto& spec : expected) {
    if (present.count(spec.id())) continue;
    if (++count <= 5) missing += (missing.empty() ? "" : ", ") + spec.id();
  }
  if (count > 0) {
    throw Error(located(dirs.front(), 0,
                        "merge: " + std::to_string(count) + " of " +
                            std::to_string(expected.size()) + " trials are missing (" + missing +
                            (count > 5 ? ", ..." : "") + ")"));
  }
}

int sweep(const SweepArgs& a) {
  const Experiment e = load_experiment(a.experiment);
  SweepOptions o;
  o.out_dir = a.out.empty() ? "out/" + e.name : a.out;
  o.jobs = a.jobs;
  o.resume = a.resume;
  o.progress = !a.quiet;
  o.shard = a.shard.empty() ? shard_from_environment(a.shard_count) : parse_shard(a.shard);
  if (a.jobs < 0) throw Error("--jobs: error: must not be negative");
  const int ran = run_sweep(e, o);
  std::cerr << "ran " << ran << " trials (shard " << o.shard.index << "/" << o.shard.count << ")\n";
  finish_summary({o.out_dir}, o.out_dir, e.name);
  return 0;
}

int check(const std::string& summary_path, const std::string& baseline_path) {
  const SweepSummary s = read_summary(summary_path);
  const Baseline b = load_baseline(baseline_path);
  bool ok = true;
  int checked = 0;
  for (const auto& base : b.rates) {
    const HeightSummary* h = nullptr;
    for (const auto& x : s.heights) {
      if (std::abs(x.height_m - base.height_m) < 1e-6) h = &x;
    }
    if (!h) {
      std::printf("%4.0f cm: not in this summary, not checked\n", base.height_m * 100);
      continue;
    }
    ++checked;
    const double p = binomial_cdf(h->successes, h->trials, base.rate);
    const bool below = p < b.level;
    ok = ok && !below;
    std::printf(
        "%4.0f cm: %d/%d climbed, baseline %.0f %%: P(X <= %d | n = %d, p = %.2f) = %.4f %s %.2f: "
        "%s\n",
        h->height_m * 100, h->successes, h->trials, 100 * base.rate, h->successes, h->trials,
        base.rate, p, below ? "<" : ">=", b.level,
        below ? "FAIL, significantly below baseline" : "ok");
  }
  if (checked == 0) throw Error(located(summary_path, 0, "shares no height with " + baseline_path));
  return ok ? 0 : 1;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "run an experiment: heights x trials, in parallel");
  auto a = std::make_shared<SweepArgs>();
  cmd->add_option("experiment", a->experiment, "the experiment YAML")->required();
  cmd->add_option("--out", a->out, "output directory (default out/NAME)");
  cmd->add_option("--jobs", a->jobs, "parallel trials (default: all cores)");
  cmd->add_flag("--resume", a->resume, "skip trials already recorded in --out");
  cmd->add_option("--shard", a->shard, "run only share I of N (0-based I/N)");
  cmd->add_option("--shard-count", a->shard_count,
                  "N for index-only schedulers (JOB_COMPLETION_INDEX)");
  cmd->add_flag("--quiet", a->quiet, "no progress lines");
  return [a] { return sweep(*a); };
}

Action add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "merge sweep shards into one summary");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("dirs", *dirs, "shard directories")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  return [dirs, out] {
    check_complete(*dirs, read_sweep_meta(dirs->front()));
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw Error(located(*out, 0, "cannot make the output directory"));
    finish_summary(*dirs, *out, experiment_name(dirs->front()));
    return 0;
  };
}

Action add_check_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("check", "fail when a success rate is significantly below its baseline");
  auto summary = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  cmd->add_option("summary", *summary, "summary.json of a sweep")->required();
  cmd->add_option("baseline", *baseline, "baseline YAML")->required();
  return [summary, baseline] { return check(*summary, *baseline); };
}

}  // namespace amosclimb::cli
