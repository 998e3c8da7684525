// amosclimb bench: a controller's scorecard on the standard tasks (the paper sweep, the four
// terrains, a robustness subset at 13 cm, the limit search), each run by the experiment engine,
// set beside the shipped scorecard of the paper's controller with fisher's exact test.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/report.hpp"
#include "amosclimb/experiment/shipped.hpp"
#include "amosclimb/experiment/stats.hpp"
#include "amosclimb/model/urdf_loader.hpp"
#include "commands.hpp"
#include "limit_search.hpp"
#include "results_io.hpp"

namespace amosclimb::cli {
namespace {

using nlohmann::json;

struct BenchArgs {
  std::vector<std::string> sets;
  bool quick = false;
  std::string out = "out/bench";
  std::string reference;
  int jobs = 0;
  bool quiet = false;
};

// one task: a shipped experiment and its quick budget (trials per cell, the cells kept)
struct Task {
  const char* name;
  const char* experiment;
  int quick_trials;
  std::vector<double> quick_heights;  // [m]; empty: every cell
};

const std::vector<Task>& tasks() {
  static const std::vector<Task> list = {
      {"paper", "paper_sweep", 3, {0.09, 0.13}},
      {"terrain", "terrain", 2, {}},
      {"robustness", "bench/robustness", 2, {}},
  };
  return list;
}

// the experiment as bench runs it: the controller's settings and the quick budget given as
// the command line's (so they are part of the config hash)
Experiment bench_experiment(const std::string& name, const BenchArgs& a, const Task* task) {
  CommandLineArgs args;
  args.sets = a.sets;
  if (a.quick && task) {
    args.trials = task->quick_trials;
    args.heights = task->quick_heights;
  }
  Experiment e = load_experiment(data_dir() + "/experiments/" + name + ".yaml", args);
  if (a.quick && !task) {
    e.limit.batch = 10;
    e.limit.min_trials = 10;
    e.limit.max_trials = 10;
    e.canonical += "\n# bench --quick: limit 10 trials";
  }
  return e;
}

SweepOptions options(const BenchArgs& a, const std::string& task) {
  SweepOptions o;
  o.out_dir = a.out + "/" + task;
  o.jobs = a.jobs;
  o.resume = true;  // a bench run that was stopped picks up where it was
  o.progress = !a.quiet;
  return o;
}

// the reference scorecard's row of a task and cell, if it has one
const json* reference_row(const json& ref, const std::string& task, const std::string& cell) {
  if (!ref.contains("tasks")) return nullptr;
  for (const auto& row : ref["tasks"]) {
    if (row.value("task", "") == task && row.value("cell", "") == cell) return &row;
  }
  return nullptr;
}

json task_rows(const Task& t, const SweepSummary& s, const json& ref) {
  json rows = json::array();
  for (const CellSummary& c : s.cells) {
    json row{{"task", t.name},       {"cell", cell_text(c.values)}, {"trials", c.trials},
             {"successes", c.successes}, {"rate", c.rate},
             {"wilson", {c.wilson_lo, c.wilson_hi}}};
    row["time_to_climb_s"] = c.time_to_climb_s ? json(c.time_to_climb_s->median) : json(nullptr);
    if (const json* r = reference_row(ref, t.name, row["cell"])) {
      const int k = (*r)["successes"], n = (*r)["trials"];
      row["reference"] = {{"successes", k},
                          {"trials", n},
                          {"fisher_p", fisher_exact_two_sided(c.successes, c.trials, k, n)}};
    } else {
      row["reference"] = nullptr;
    }
    rows.push_back(row);
  }
  return rows;
}

// h50 and h95 where the fit puts them inside the searched range; outside it (a controller
// that climbs nothing or everything there) the estimate is left out, the counts say why
json limit_json(const LimitResult& r, const LimitConfig& range, double leg) {
  int successes = 0;
  for (const auto& c : r.counts) successes += c.successes;
  json j{{"trials", r.trials}, {"successes", successes}, {"note", r.note}};
  for (const auto& est : r.estimates) {
    if (!(est.height_m >= range.lo_m && est.height_m <= range.hi_m)) continue;
    const std::string key = "h" + number_text(100 * est.target);
    j[key] = {{"height_m", est.height_m},
              {"interval_m", {est.interval.lo, est.interval.hi}},
              {"leg_percent", 100 * est.height_m / leg}};
  }
  return j;
}

std::string percent(double r) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100 * r);
  return buf;
}

std::string fixed(double v, const char* format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string markdown(const json& card) {
  std::string md = "# amosclimb scorecard\n\ncontroller settings: ";
  for (const auto& s : card["sets"]) md += "`" + s.get<std::string>() + "` ";
  md += card["sets"].empty() ? "(defaults: the paper's reactive controller)" : "";
  md += "\nbudget: " + card["budget"].get<std::string>() + ", wall time " +
        fixed(card["wall_time_s"], "%.0f") + " s\n\n";
  md += "| task | cell | climbed | rate | Wilson 95 % | time to climb [s] | reference | Fisher p |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : card["tasks"]) {
    const auto& ref = row["reference"];
    md += "| " + row["task"].get<std::string>() + " | " + row["cell"].get<std::string>() + " | " +
          std::to_string(row["successes"].get<int>()) + "/" +
          std::to_string(row["trials"].get<int>()) + " | " + percent(row["rate"]) + " | " +
          percent(row["wilson"][0]) + " - " + percent(row["wilson"][1]) + " | " +
          (row["time_to_climb_s"].is_null() ? "-" : fixed(row["time_to_climb_s"], "%.1f")) +
          " | " +
          (ref.is_null() ? "-"
                         : std::to_string(ref["successes"].get<int>()) + "/" +
                               std::to_string(ref["trials"].get<int>())) +
          " | " + (ref.is_null() ? "-" : fixed(ref["fisher_p"], "%.3g")) + " |\n";
  }
  const json& lim = card["limit"];
  md += "\nlimit (" + std::to_string(lim["successes"].get<int>()) + " of " +
        std::to_string(lim["trials"].get<int>()) + " trials climbed, " +
        lim["note"].get<std::string>() + "):";
  for (const char* key : {"h50", "h95"}) {
    if (!lim.contains(key)) {
      md += std::string(" ") + key + " not within the searched heights;";
      continue;
    }
    const auto& h = lim[key];
    md += std::string(" ") + key + " " + fixed(100 * h["height_m"].get<double>(), "%.1f") +
          " cm [" + fixed(100 * h["interval_m"][0].get<double>(), "%.1f") + ", " +
          fixed(100 * h["interval_m"][1].get<double>(), "%.1f") + "] = " +
          fixed(h["leg_percent"], "%.0f") + " % of the leg length;";
  }
  return md + "\n";
}

json read_reference(const BenchArgs& a) {
  std::string path = a.reference;
  if (path.empty()) {
    path = data_dir() + "/experiments/results/bench/scorecard_reactive" +
           (a.quick ? "_quick" : "") + ".json";
    if (!std::filesystem::exists(path)) return json::object();
  }
  std::ifstream in(path);
  if (!in) throw Error(located(path, 0, "cannot open the reference scorecard"));
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    throw Error(located(path, 0, "is not a scorecard (json)"));
  }
}

int bench(const BenchArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const json ref = read_reference(a);
  // every task's experiment is read (and the controller checked) before any trial runs
  std::vector<Experiment> experiments;
  for (const Task& t : tasks()) experiments.push_back(bench_experiment(t.experiment, a, &t));
  const Experiment limit_e = bench_experiment("bench/limit", a, nullptr);
  const Scenario probe = load_scenario(limit_e.scenario, limit_e.overrides);
  json card{{"schema_version", 1}, {"budget", a.quick ? "quick" : "full"}, {"sets", a.sets}};
  card["tasks"] = json::array();
  for (size_t i = 0; i < tasks().size(); ++i) {
    const SweepOptions o = options(a, tasks()[i].name);
    run_sweep(experiments[i], o);
    const SweepSummary s = finish_summary({o.out_dir}, o.out_dir, experiments[i]);
    for (auto& row : task_rows(tasks()[i], s, ref)) card["tasks"].push_back(row);
  }
  const LimitResult lim = run_limit_search(limit_e, options(a, "limit"), {0.5, 0.95});
  card["limit"] = limit_json(lim, limit_e.limit, mean_leg_length(load_urdf(probe.robot.urdf)));
  if (ref.contains("limit")) card["reference_limit"] = ref["limit"];
  card["wall_time_s"] =
      std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::filesystem::create_directories(a.out);
  std::ofstream(a.out + "/scorecard.json") << card.dump(2) << "\n";
  std::ofstream(a.out + "/scorecard.md") << markdown(card);
  std::cout << markdown(card) << "bench: " << a.out << "/scorecard.md, scorecard.json\n";
  return 0;
}

}  // namespace

Action add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "score a controller on the standard tasks");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("--set", a->sets, "a scenario setting for every task (controller.type=NAME)");
  cmd->add_flag("--quick", a->quick,
                "the reduced budget for CI: 9 and 13 cm x 3, terrain and robustness x 2, "
                "limit 10 trials");
  cmd->add_option("--out", a->out, "output directory")->capture_default_str();
  cmd->add_option("--reference", a->reference,
                  "scorecard.json to compare with (default: the paper controller's, shipped)");
  cmd->add_option("--jobs", a->jobs, "parallel trials (default: all cores)");
  cmd->add_flag("--quiet", a->quiet, "no progress lines");
  return [a] { return bench(*a); };
}

}  // namespace amosclimb::cli
