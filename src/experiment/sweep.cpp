// the batch runner: a fork-per-trial process pool with atomic per-trial records.
#include "amosclimb/experiment/sweep.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "amosclimb/core/error.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(located(path, 0, "cannot open the file"));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string trial_path(const std::string& dir, const TrialSpec& s) {
  return dir + "/trials/" + s.id() + ".json";
}

// everything a worker needs, prepared once in the parent and inherited by fork
struct SweepContext {
  const Experiment& experiment;
  std::string scenario_text;
  RobotModel model;
  std::string hash;
};

TrialRecord make_record(const TrialSpec& spec, const TrialResult& r, const std::string& hash) {
  TrialRecord rec;
  rec.id = spec.id();
  rec.index = spec.index;
  rec.height_m = spec.height_m;
  rec.trial = spec.trial;
  rec.seed = spec.seed;
  rec.outcome = r.outcome;
  rec.message = r.message;
  rec.reason = r.reason;
  rec.time_to_climb_s = r.time_to_climb_s;
  rec.max_pitch_deg = r.max_pitch_deg;
  rec.max_backbone_deg = r.max_backbone_deg;
  rec.com_elevation_m = r.com_elevation_m;
  rec.max_torque_ratio = r.max_torque_ratio;
  rec.max_torque_joint = r.max_torque_joint;
  rec.max_stop_torque_ratio = r.max_stop_torque_ratio;
  rec.max_joint_power_w = r.max_joint_power_w;
  rec.max_drive_power_w = r.max_drive_power_w;
  rec.foot_friction_p95 = r.foot_friction_p95;
  rec.foot_friction_max = r.foot_friction_max;
  rec.sim_time_s = r.sim_time_s;
  rec.wall_time_s = r.wall_time_s;
  rec.real_time_factor = r.real_time_factor;
  rec.final_pose = r.final_pose;
  rec.overrides = spec.overrides;
  rec.config_hash = hash;
  rec.version = AMOSCLIMB_VERSION;
  return rec;
}

// the worker: runs one trial and writes its record; never returns
[[noreturn]] void run_worker(const SweepContext& ctx, const TrialSpec& spec,
                             const std::string& dir) {
  int code = 0;
  try {
    const Scenario s = parse_scenario(ctx.scenario_text, ctx.experiment.scenario, spec.overrides);
    const TrialResult r = run_trial(ctx.model, s, spec.seed);
    write_atomically(trial_path(dir, spec), record_to_json(make_record(spec, r, ctx.hash)));
  } catch (const std::exception& e) {
    std::cerr << spec.id() << ": " << e.what() << "\n";
    code = 3;
  }
  std::fflush(nullptr);
  _exit(code);
}

// a worker that crashed by itself (not stopped from outside)
bool crashed(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status) != 0;
  const int sig = WTERMSIG(status);
  return sig == SIGSEGV || sig == SIGFPE || sig == SIGABRT || sig == SIGBUS || sig == SIGILL;
}

// a worker that died without a record: the trial is recorded as a numerical failure
void record_crash(const SweepContext& ctx, const TrialSpec& spec, const std::string& dir,
                  int status) {
  TrialResult r;
  r.outcome = Outcome::kNumericalFailure;
  r.message = WIFSIGNALED(status)
                  ? "worker killed by signal " + std::to_string(WTERMSIG(status))
                  : "worker exited with code " + std::to_string(WEXITSTATUS(status));
  write_atomically(trial_path(dir, spec), record_to_json(make_record(spec, r, ctx.hash)));
}

class Progress {
 public:
  Progress(int total, bool enabled)
      : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)) {}

  void done(const TrialSpec& spec, Outcome o) {
    ++done_;
    if (o == Outcome::kClimbed) ++successes_;
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    const double eta = done_ ? elapsed / done_ * (total_ - done_) : 0.0;
    char line[200];
    std::snprintf(line, sizeof line, "[%d/%d] climbed %d  eta %.0f s  last %s: %s", done_, total_,
                  successes_, eta, spec.id().c_str(), to_string(o));
    if (tty_) {
      std::fprintf(stderr, "\r\033[K%s", line);
      if (done_ == total_) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
  }

 private:
  using clock = std::chrono::steady_clock;
  int total_, done_ = 0, successes_ = 0;
  bool enabled_, tty_;
  clock::time_point start_ = clock::now();
};

Outcome outcome_of(const std::string& path) {
  try {
    return record_from_json(read_text(path), path).outcome;
  } catch (const Error&) {
    return Outcome::kNumericalFailure;
  }
}

// what a killed sweep leaves: files written through path.tmp.PID but never renamed
void remove_stale_temporaries(const std::string& dir) {
  for (const std::string& d : {dir, dir + "/trials"}) {
    for (const auto& entry : fs::directory_iterator(d)) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos)
        fs::remove(entry.path());
    }
  }
}

void prepare_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir + "/trials", ec);
  const std::string probe = dir + "/trials/.write_test";
  std::ofstream out(probe);
  if (ec || !out) throw Error(located(dir, 0, "cannot write to the output directory"));
  out.close();
  fs::remove(probe);
  remove_stale_temporaries(dir);
}

std::vector<TrialSpec> pending_trials(const Experiment& e, const SweepOptions& o) {
  std::vector<TrialSpec> todo;
  for (const auto& spec : expand_trials(e)) {
    if (spec.index % o.shard.count != o.shard.index) continue;
    if (o.resume && fs::exists(trial_path(o.out_dir, spec))) continue;
    todo.push_back(spec);
  }
  return todo;
}

// records made with another configuration (or program version) must not be mixed in
void check_resumable(const std::string& dir, const std::string& hash) {
  for (const auto& r : read_records({dir})) {
    if (r.config_hash != hash || r.version != AMOSCLIMB_VERSION) {
      throw Error(located(dir, 0,
                          "holds trial " + r.id + " of another configuration (hash " +
                              r.config_hash + ", version " + r.version +
                              "); resume needs the same experiment"));
    }
  }
}

void write_meta(const SweepContext& ctx, const std::string& dir) {
  const SweepMeta m{fs::absolute(ctx.experiment.source).string(),
                    fs::absolute(ctx.experiment.scenario).string(), ctx.hash, AMOSCLIMB_VERSION};
  write_atomically(dir + "/sweep.json", sweep_meta_to_json(m));
}

}  // namespace

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    out.flush();
    if (!out) {
      fs::remove(tmp);
      throw Error(located(path, 0, "cannot write the file"));
    }
  }
  fs::rename(tmp, path);
}

std::string experiment_hash(const Experiment& e, const std::string& scenario_text,
                            const std::string& urdf_text) {
  return fnv1a(e.canonical + "\n--\n" + scenario_text + "\n--\n" + urdf_text);
}

std::string experiment_hash(const Experiment& e) {
  const Scenario s = load_scenario(e.scenario, e.overrides);
  return experiment_hash(e, read_text(e.scenario), read_text(s.robot.urdf));
}

int run_sweep(const Experiment& e, const SweepOptions& o) {
  const std::string scenario_text = read_text(e.scenario);
  // check the scenario (and its urdf) before any worker starts or anything is written
  const Scenario probe = parse_scenario(scenario_text, e.scenario, e.overrides);
  SweepContext ctx{e, scenario_text, load_urdf(probe.robot.urdf), ""};
  ctx.hash = experiment_hash(e, scenario_text, read_text(probe.robot.urdf));
  prepare_dir(o.out_dir);
  if (o.resume) check_resumable(o.out_dir, ctx.hash);
  write_meta(ctx, o.out_dir);
  const auto todo = pending_trials(e, o);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(static_cast<int>(todo.size()), o.progress);
  std::map<pid_t, TrialSpec> running;
  size_t next = 0;
  std::fflush(nullptr);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = fork();
      if (pid < 0) throw Error("sweep: fork failed");
      if (pid == 0) run_worker(ctx, todo[next], o.out_dir);
      running[pid] = todo[next++];
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const TrialSpec spec = it->second;
    running.erase(it);
    const std::string path = trial_path(o.out_dir, spec);
    if (!fs::exists(path)) {
      // a worker stopped from outside (time limit, ctrl-c) leaves no record: resume reruns it
      if (!crashed(status)) {
        progress.done(spec, Outcome::kTimeout);
        continue;
      }
      record_crash(ctx, spec, o.out_dir, status);
    }
    progress.done(spec, outcome_of(path));
  }
  return static_cast<int>(todo.size());
}

Shard parse_shard(const std::string& text) {
  Shard s;
  int i = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 || i < 0 || i >= n) {
    throw Error("--shard " + text + ": error: expected I/N with 0 <= I < N");
  }
  s.index = i;
  s.count = n;
  return s;
}

namespace {

bool env_int(const char* name, long& out) {
  const char* v = std::getenv(name);
  if (!v || !*v) return false;
  char* end = nullptr;
  out = std::strtol(v, &end, 10);
  if (*end != '\0')
    throw Error(std::string("environment: error: ") + name + "='" + v + "' is not an integer");
  return true;
}

}  // namespace

Shard shard_from_environment(int explicit_count) {
  long id = 0, count = 0, lo = 0, hi = 0;
  if (env_int("SLURM_ARRAY_TASK_ID", id)) {
    if (!env_int("SLURM_ARRAY_TASK_COUNT", count)) {
      if (!env_int("SLURM_ARRAY_TASK_MIN", lo) || !env_int("SLURM_ARRAY_TASK_MAX", hi)) {
        throw Error(
            "environment: error: SLURM_ARRAY_TASK_ID without SLURM_ARRAY_TASK_COUNT or MIN/MAX");
      }
      count = hi - lo + 1;
      id -= lo;
    } else if (env_int("SLURM_ARRAY_TASK_MIN", lo)) {
      id -= lo;
    }
  } else if (env_int("JOB_COMPLETION_INDEX", id)) {
    count = explicit_count;
    if (count < 1) throw Error("environment: error: JOB_COMPLETION_INDEX needs --shard-count N");
  } else if (env_int("AWS_BATCH_JOB_ARRAY_INDEX", id)) {
    if (!env_int("AWS_BATCH_JOB_ARRAY_SIZE", count)) {
      count = explicit_count;
      if (count < 1)
        throw Error("environment: error: AWS_BATCH_JOB_ARRAY_INDEX needs AWS_BATCH_JOB_ARRAY_SIZE");
    }
  } else {
    return Shard{};
  }
  if (count < 1 || id < 0 || id >= count) {
    throw Error("environment: error: array index " + std::to_string(id) + " outside 0.." +
                std::to_string(count - 1));
  }
  return Shard{static_cast<int>(id), static_cast<int>(count)};
}

std::vector<TrialRecord> read_records(const std::vector<std::string>& dirs) {
  std::map<std::string, TrialRecord> by_id;
  for (const auto& dir : dirs) {
    const std::string trials = dir + "/trials";
    if (!fs::is_directory(trials)) throw Error(located(dir, 0, "holds no trials/ folder"));
    for (const auto& entry : fs::directory_iterator(trials)) {
      const std::string p = entry.path().string();
      if (entry.path().extension() != ".json") continue;
      TrialRecord r = record_from_json(read_text(p), p);
      by_id[r.id] = r;
    }
  }
  std::vector<TrialRecord> out;
  for (auto& kv : by_id) out.push_back(kv.second);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  return out;
}

}  // namespace amosclimb
