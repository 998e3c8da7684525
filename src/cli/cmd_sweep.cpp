// amosclimb sweep / merge / check: the batch runner, shard merging and the regression check.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/stats.hpp"
#include "amosclimb/experiment/sweep.hpp"
#include "commands.hpp"
#include "results_io.hpp"

namespace amosclimb::cli {
namespace {

struct SweepArgs {
  std::string experiment;
  CommandLineArgs command_line;
  std::string heights;
  std::string out;
  int jobs = 0;
  bool resume = false;
  bool force = false;
  std::string shard;
  int shard_count = 0;
  bool quiet = false;
  bool count = false;
  double max_wall = 900.0;
};

std::string id_list(const std::vector<std::string>& ids) {
  std::string t;
  for (size_t i = 0; i < ids.size() && i < 10; ++i) t += (i ? ", " : "") + ids[i];
  return ids.size() > 10 ? t + ", ..." : t;
}

// a finished sweep is not run again by accident: --resume completes it, --force reruns it
// (a directory of another experiment is refused by the sweep itself, naming it)
void refuse_finished(const std::string& dir, const SweepArgs& a, const Experiment& e) {
  if (a.resume && a.force) throw Error("--force: error: give --resume or --force, not both");
  if (a.resume || a.force || !std::filesystem::exists(dir + "/summary.json")) return;
  if (!std::filesystem::exists(dir + "/sweep.json") ||
      read_sweep_meta(dir).config_hash != experiment_hash(e))
    return;
  throw Error(located(dir, 0,
                      "holds a finished sweep (summary.json); --resume runs only missing "
                      "trials, --force runs every trial again"));
}

int sweep(SweepArgs a) {
  if (!a.heights.empty()) a.command_line.heights = parse_heights(a.heights);
  const Experiment e = load_experiment(a.experiment, a.command_line);
  if (a.count) {
    std::cout << expand_trials(e).size() << "\n";
    return 0;
  }
  SweepOptions o;
  o.out_dir = a.out.empty() ? "out/" + e.name : a.out;
  refuse_finished(o.out_dir, a, e);
  o.out_given = !a.out.empty();
  o.jobs = a.jobs;
  o.resume = a.resume;
  o.progress = !a.quiet;
  o.shard = a.shard.empty() ? shard_from_environment(a.shard_count) : parse_shard(a.shard);
  if (a.jobs < 0) throw Error("--jobs: error: must not be negative");
  if (!(a.max_wall >= 0)) throw Error("--max-wall: error: must not be negative");
  o.max_wall_s = a.max_wall;
  const SweepReport report = run_sweep(e, o);
  if (!a.quiet) {
    std::cerr << "ran " << report.ran << " trials (shard " << o.shard.index << "/"
              << o.shard.count << ")\n";
  }
  if (!report.missing.empty()) {
    std::cerr << "sweep: error: " << report.missing.size()
              << " trials have no record (their worker was stopped from outside): "
              << id_list(report.missing) << "; rerun them with --resume\n";
    return 1;
  }
  // the summary only when every planned trial of this shard has its record
  const auto planned = shard_of(expand_trials(e), o.shard);
  finish_summary({o.out_dir}, o.out_dir, e, a.quiet, false, &planned, report.hash);
  if (!report.watchdog.empty()) {
    std::cerr << "sweep: error: " << report.watchdog.size()
              << " trials were ended by the watchdog (stopped or wedged workers, recorded as "
                 "timeout): "
              << id_list(report.watchdog) << "; --resume reruns them\n";
    return 1;
  }
  if (!report.errors.empty()) {
    std::cerr << "sweep: error: " << report.errors.size()
              << " trials could not run (outcome 'error', see their records): "
              << id_list(report.errors) << "; --resume retries them\n";
    return 1;
  }
  return 0;
}

int check(const std::string& summary_path, const std::string& baseline_path) {
  const SweepSummary s = read_summary(summary_path);
  const Baseline b = load_baseline(baseline_path);
  for (const auto& base : b.cells) {
    if (!find_cell(s, base.values)) {
      throw Error(located(baseline_path, base.line,
                          "cell " + cell_text(base.values) + " is missing from " + summary_path));
    }
  }
  bool ok = true;
  for (const auto& base : b.cells) {
    const CellSummary& c = *find_cell(s, base.values);
    const double p = binomial_cdf(c.successes, c.trials, base.rate);
    const bool below = p < b.level;
    ok = ok && !below;
    std::printf(
        "%s: %d/%d climbed, baseline %.0f %%: P(X <= %d | n = %d, p = %.2f) = %.4f %s %.2f: %s\n",
        cell_text(c.values).c_str(), c.successes, c.trials, 100 * base.rate, c.successes, c.trials,
        base.rate, p, below ? "<" : ">=", b.level,
        below ? "FAIL, significantly below baseline" : "ok");
  }
  return ok ? 0 : 1;
}

}  // namespace

Action add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "run an experiment: cells x trials, in parallel");
  auto a = std::make_shared<SweepArgs>();
  cmd->add_option("experiment", a->experiment, "the experiment YAML")->required();
  cmd->add_option("--out", a->out, "output directory (default out/NAME)");
  cmd->add_option("--set", a->command_line.sets,
                  "override a scenario value for every trial: dotted.key=value (after the "
                  "file's set)")
      ->allow_extra_args(false);
  cmd->add_option("--heights", a->heights,
                  "step heights [m], comma-separated, instead of the file's (e.g. 0.09,0.11)");
  auto* trials = cmd->add_option("--trials", a->command_line.trials,
                                 "trials per cell, instead of the file's");
  cmd->add_option("--jobs", a->jobs, "parallel trials (default: all cores)");
  cmd->add_flag("--resume", a->resume, "skip trials already recorded in --out");
  cmd->add_flag("--force", a->force, "run every trial again in an --out that holds a finished sweep");
  cmd->add_option("--shard", a->shard, "run only share I of N (0-based I/N)");
  cmd->add_option("--shard-count", a->shard_count,
                  "N for index-only schedulers (JOB_COMPLETION_INDEX)");
  cmd->add_flag("--quiet", a->quiet, "print nothing but errors");
  cmd->add_flag("--count", a->count, "print the number of trials and exit");
  cmd->add_option("--max-wall", a->max_wall,
                  "wall-clock guard per trial [s]: past it a trial ends as a timeout (0: none)")
      ->capture_default_str();
  return [a, trials] {
    if (trials->count() > 0 && a->command_line.trials == 0)
      throw Error("--trials 0: error: must be 1..100000");
    return sweep(*a);
  };
}

Action add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "merge sweep shards into one summary");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("dirs", *dirs, "shard directories")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  return [dirs, out] {
    const SweepMeta meta = read_sweep_meta(dirs->front());
    for (const auto& d : *dirs) {
      const SweepMeta other = read_sweep_meta(d);
      if (other.config_hash != meta.config_hash)
        throw Error(located(d, 0,
                            "holds another experiment (hash " + other.config_hash + ", " +
                                dirs->front() + " has " + meta.config_hash + ")"));
    }
    const Experiment e = load_experiment(meta.experiment, meta.command_line);
    // a merge of shards must hold every trial of the experiment, each record checked
    const auto planned = expand_trials(e);
    planned_records(*dirs, planned, meta.config_hash);
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw Error(located(*out, 0, "cannot make the output directory"));
    finish_summary(*dirs, *out, e, false, false, &planned, meta.config_hash);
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
