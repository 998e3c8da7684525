// the batch runner: a fork-per-trial process pool with atomic per-trial records.
#include "amosclimb/experiment/sweep.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "amosclimb/core/error.hpp"
#include "amosclimb/core/file_text.hpp"
#include "amosclimb/experiment/trial.hpp"
#include "amosclimb/model/urdf_loader.hpp"

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

// scenarios, urdfs and trial records: each a few kilobytes
std::string read_text(const std::string& path) {
  return read_file_bounded(path, "the file", 64u << 20, "not an input or a trial record");
}

std::string fnv1a(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(text_hash(text)));
  return buf;
}

std::string trial_path(const std::string& dir, const TrialSpec& s) {
  return dir + "/trials/" + s.id() + ".json";
}

// everything a worker needs, prepared once in the parent and inherited by fork
struct SweepContext {
  const Experiment& experiment;
  std::map<std::string, std::string> scenario_text;  // by path: the experiment's and variants'
  RobotModel model;
  std::string hash;
};

TrialRecord make_record(const TrialSpec& spec, const TrialResult& r, const std::string& hash,
                        std::optional<double> height) {
  TrialRecord rec;
  rec.id = spec.id();
  rec.index = spec.index;
  rec.trial = spec.trial;
  rec.seed = spec.seed;
  rec.cell = spec.cell.values;
  rec.drawn = spec.drawn;
  rec.height_m = height;
  rec.result = r;
  rec.overrides = spec.overrides;
  rec.config_hash = hash;
  rec.version = AMOSCLIMB_VERSION;
  return rec;
}

// a worker that cannot write its record exits with this plus the errno
constexpr int kWriteFailedExit = 100;

// the test hook AMOSCLIMB_TEST_FAULT=KIND:TRIAL_ID makes one worker misbehave, so that the
// fault-injection tests need no timing: stop (SIGSTOP itself), sigkill (killed as from
// outside), kill-parent (SIGKILL its parent, then wait to be ended with it), enospc (its
// record write fails with ENOSPC)
std::string test_fault(const TrialSpec& spec) {
  const char* v = std::getenv("AMOSCLIMB_TEST_FAULT");
  if (!v) return "";
  const std::string text = v;
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.substr(colon + 1) != spec.id()) return "";
  return text.substr(0, colon);
}

void apply_test_fault(const std::string& fault) {
  if (fault == "stop") ::raise(SIGSTOP);
  if (fault == "sigkill") ::raise(SIGKILL);
  if (fault == "kill-parent") {
    ::kill(::getppid(), SIGKILL);
    ::alarm(30);  // a worker that outlives its parent ends here at the latest
    for (;;) ::pause();
  }
}

// the worker dies with the parent that forked it (parent_pid), even by SIGKILL
void die_with_parent(pid_t parent_pid) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent_pid) _exit(1);
}

// the worker: runs one trial and writes its record; never returns. lock_fd: the directory
// lock, closed here so that a worker never holds it
[[noreturn]] void run_worker(const SweepContext& ctx, const TrialSpec& spec, const SweepOptions& o,
                             pid_t parent_pid, int lock_fd) {
  die_with_parent(parent_pid);
  if (lock_fd >= 0) ::close(lock_fd);
  const std::string fault = test_fault(spec);
  apply_test_fault(fault);
  TrialRecord rec;
  try {
    const std::string& path = spec.cell.scenario;
    const Scenario s = parse_scenario(ctx.scenario_text.at(path), path, spec.overrides);
    TrialHooks hooks;
    hooks.max_wall_s = o.max_wall_s;
    const TrialResult r = run_trial(ctx.model, s, spec.seed, hooks);
    const auto height = s.step ? std::optional<double>(s.step->height) : std::nullopt;
    rec = make_record(spec, r, ctx.hash, height);
  } catch (const std::exception& e) {
    // a setup error is its own outcome, retried on resume
    TrialResult r;
    r.outcome = Outcome::kError;
    r.message = e.what();
    rec = make_record(spec, r, ctx.hash, std::nullopt);
  }
  std::fflush(nullptr);
  // the parent reports a failed write once, with its errno
  if (fault == "enospc") _exit(kWriteFailedExit + ENOSPC);
  try {
    write_atomically(trial_path(o.out_dir, spec), record_to_json(rec));
  } catch (const WriteError& e) {
    _exit(kWriteFailedExit + std::min(e.code, 155));
  } catch (const std::exception&) {
    _exit(kWriteFailedExit);
  }
  _exit(0);
}

// a worker that crashed by itself (not stopped from outside)
bool crashed(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status) != 0;
  const int sig = WTERMSIG(status);
  return sig == SIGSEGV || sig == SIGFPE || sig == SIGABRT || sig == SIGBUS || sig == SIGILL;
}

// the errno of a worker that could not write its record, or -1
int write_failure(int status) {
  if (!WIFEXITED(status) || WEXITSTATUS(status) < kWriteFailedExit) return -1;
  return WEXITSTATUS(status) - kWriteFailedExit;
}

// a record the parent writes for its worker: a crash without a record (ode giving up, exit 3,
// is a numerical failure, anything else an error), or the watchdog's timeout
void record_for_worker(const SweepContext& ctx, const TrialSpec& spec, const std::string& dir,
                       Outcome outcome, const std::string& message, const std::string& reason) {
  TrialResult r;
  r.outcome = outcome;
  r.message = message;
  r.reason = reason;
  write_atomically(trial_path(dir, spec),
                   record_to_json(make_record(spec, r, ctx.hash, std::nullopt)));
}

void record_crash(const SweepContext& ctx, const TrialSpec& spec, const std::string& dir,
                  int status) {
  const bool ode = WIFEXITED(status) && WEXITSTATUS(status) == 3;
  record_for_worker(ctx, spec, dir, ode ? Outcome::kNumericalFailure : Outcome::kError,
                    WIFSIGNALED(status)
                        ? "worker crashed with signal " + std::to_string(WTERMSIG(status))
                        : "worker exited with code " + std::to_string(WEXITSTATUS(status)),
                    "");
}

class Progress {
 public:
  Progress(int total, bool enabled)
      : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)) {}

  void done(const TrialSpec& spec, Outcome o) {
    ++done_;
    if (o == Outcome::kClimbed) ++climbed_;
    if (o == Outcome::kReached) ++reached_;
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    const double eta = done_ ? elapsed / done_ * (total_ - done_) : 0.0;
    char line[200];
    std::snprintf(line, sizeof line, "[%d/%d] %s  eta %.0f s  last %s: %s", done_, total_,
                  successes().c_str(), eta, spec.id().c_str(), to_string(o));
    if (tty_) {
      std::fprintf(stderr, "\r\033[K%s", line);
      if (done_ == total_) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
  }

 private:
  using clock = std::chrono::steady_clock;

  // "climbed N" on a step, "reached N" on a terrain goal, both when an experiment has both
  std::string successes() const {
    std::string text;
    if (climbed_ > 0 || reached_ == 0) text = "climbed " + std::to_string(climbed_);
    if (reached_ > 0) text += (text.empty() ? "" : " ") + ("reached " + std::to_string(reached_));
    return text;
  }

  int total_, done_ = 0, climbed_ = 0, reached_ = 0;
  bool enabled_, tty_;
  clock::time_point start_ = clock::now();
};

Outcome outcome_of(const std::string& path) {
  try {
    return record_from_json(read_text(path), path).result.outcome;
  } catch (const Error&) {
    return Outcome::kError;
  }
}

// a record the watchdog wrote: not a result of the trial, so rerun on resume like an error
bool retried_on_resume(const TrialRecord& r) {
  return r.result.outcome == Outcome::kError || r.result.reason == kWatchdogReason;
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

// the shard's trials that need a run. on resume a record stands when it is the planned trial's
// and reproduces its checksum; anything else is moved to trials/rejected/ with the reason
std::vector<TrialSpec> pending_trials(const std::vector<TrialSpec>& specs, const SweepOptions& o,
                                      const std::string& hash) {
  std::vector<TrialSpec> todo;
  for (const auto& spec : shard_of(specs, o.shard)) {
    if (o.resume && fs::exists(trial_path(o.out_dir, spec))) {
      TrialRecord r;
      const std::string why = check_record(o.out_dir, spec, hash, &r);
      if (!why.empty()) reject_record(o.out_dir, spec.id(), why);
      // an error (not physics) is retried on resume; every other record stands
      if (why.empty() && !retried_on_resume(r)) continue;
    }
    todo.push_back(spec);
  }
  return todo;
}

// one sweep at a time per directory: an advisory lock held for the sweep's life
class DirLock {
 public:
  explicit DirLock(const std::string& dir) {
    const std::string path = dir + "/.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(located(dir, 0, "cannot create the lock file .lock"));
    // a lock on a file another sweep has just removed does not count
    struct stat held {}, named {};
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0 || ::fstat(fd_, &held) != 0 ||
        ::stat(path.c_str(), &named) != 0 || held.st_ino != named.st_ino) {
      ::close(fd_);
      throw Error(located(dir, 0, "another sweep is writing to this directory (.lock is held)"));
    }
    path_ = path;
  }
  // the lock file goes with the sweep: removed while still held
  ~DirLock() {
    ::unlink(path_.c_str());
    ::close(fd_);
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
};

// an --out that already holds another experiment's trials is refused before anything runs
void check_foreign(const std::string& dir, const std::string& hash) {
  if (!fs::exists(dir + "/sweep.json")) return;
  const SweepMeta m = read_sweep_meta(dir);
  if (m.config_hash == hash && m.version == AMOSCLIMB_VERSION) return;
  throw Error(located(dir, 0,
                      "holds another experiment (" + m.experiment + ", hash " + m.config_hash +
                          "); choose another --out or remove it"));
}

// records made with another configuration (or program version) must not be mixed in
// (unreadable records are not an answer here: resume moves them aside)
void check_resumable(const std::string& dir, const std::string& hash) {
  for (const auto& entry : fs::directory_iterator(dir + "/trials")) {
    if (entry.path().extension() != ".json" || !entry.is_regular_file()) continue;
    TrialRecord r;
    try {
      r = record_from_json(read_text(entry.path().string()), entry.path().string());
    } catch (const Error&) {
      continue;
    }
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
                    fs::absolute(ctx.experiment.scenario).string(), ctx.hash, AMOSCLIMB_VERSION,
                    ctx.experiment.command_line};
  write_atomically(dir + "/sweep.json", sweep_meta_to_json(m));
}

}  // namespace

WriteError::WriteError(const std::string& path, int error)
    : Error(located(path, 0, std::string("cannot write the file (") + std::strerror(error) + ")")),
      code(error) {}

void write_atomically(const std::string& path, const std::string& text) {
  // a fresh name beside the target (mkstemp: O_EXCL, never through a planted link)
  std::string tmp = path + ".tmp." + std::to_string(::getpid()) + ".XXXXXX";
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd < 0) throw WriteError(path, errno);
  size_t written = 0;
  int error = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    written += static_cast<size_t>(n);
  }
  if (!error && (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0)) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (!error && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error) {
    ::unlink(tmp.c_str());
    throw WriteError(path, error);
  }
}

std::string experiment_hash(const Experiment& e, const std::string& scenario_texts,
                            const std::string& urdf_text) {
  return fnv1a(e.canonical + "\n--\n" + scenario_texts + "\n--\n" + urdf_text);
}

std::string scenario_texts(const Experiment& e) {
  std::string text = read_text(e.scenario);
  for (const Factor& f : e.factors) {
    for (const std::string& path : f.scenarios) {
      if (!path.empty()) text += "\n--\n" + read_text(path);
    }
  }
  return text;
}

std::string experiment_hash(const Experiment& e) {
  const Scenario s = load_scenario(e.scenario, e.overrides);
  return experiment_hash(e, scenario_texts(e), read_text(s.robot.urdf));
}

namespace {

using Clock = std::chrono::steady_clock;

// the running workers; whatever ends the pool (an error, an exception) ends them first
class Workers {
 public:
  struct Entry {
    TrialSpec spec;
    Clock::time_point deadline;
  };
  ~Workers() { stop_all(); }
  void stop_all() {
    for (const auto& kv : running_) ::kill(kv.first, SIGKILL);
    for (const auto& kv : running_) ::waitpid(kv.first, nullptr, 0);
    running_.clear();
  }
  std::map<pid_t, Entry>& running() { return running_; }

 private:
  std::map<pid_t, Entry> running_;
};

// the parent's watchdog: a worker past --max-wall by its grace is stopped or wedged
Clock::time_point deadline_of(const SweepOptions& o) {
  if (o.max_wall_s <= 0) return Clock::time_point::max();
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(o.max_wall_s * 1.1 + 2.0));
}

// the next worker to end (or to be ended by the watchdog): pid and status, or -1 when none runs
pid_t next_ended(Workers& workers, int& status, bool& by_watchdog) {
  by_watchdog = false;
  while (!workers.running().empty()) {
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) return pid;
    if (pid < 0 && errno != EINTR) return -1;
    for (const auto& [p, entry] : workers.running()) {
      if (Clock::now() < entry.deadline) continue;
      ::kill(p, SIGKILL);
      ::waitpid(p, &status, 0);
      by_watchdog = true;
      return p;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

// the worker pool: at most `jobs` forked workers, one trial each
SweepReport run_pool(const SweepContext& ctx, const std::vector<TrialSpec>& todo,
                     const SweepOptions& o, int lock_fd) {
  SweepReport report;
  report.ran = static_cast<int>(todo.size());
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(static_cast<int>(todo.size()), o.progress);
  Workers workers;
  auto& running = workers.running();
  const pid_t parent = ::getpid();
  size_t next = 0;
  std::fflush(nullptr);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = fork();
      if (pid < 0)
        throw Error(std::string("sweep: error: fork failed (") + std::strerror(errno) + ")");
      if (pid == 0) run_worker(ctx, todo[next], o, parent, lock_fd);
      running[pid] = {todo[next++], deadline_of(o)};
    }
    int status = 0;
    bool by_watchdog = false;
    const pid_t pid = next_ended(workers, status, by_watchdog);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const TrialSpec spec = it->second.spec;
    running.erase(it);
    const int write_error = write_failure(status);
    if (write_error >= 0) {
      // the disk is full (or gone): end every worker, then say so once
      workers.stop_all();
      throw Error(located(trial_path(o.out_dir, spec), 0,
                          std::string("cannot write the trial record (") +
                              std::strerror(write_error) +
                              "); the sweep stopped its workers, --resume continues it"));
    }
    const std::string path = trial_path(o.out_dir, spec);
    if (by_watchdog) {
      record_for_worker(ctx, spec, o.out_dir, Outcome::kTimeout,
                        "the sweep's watchdog ended the worker after " +
                            number_text(o.max_wall_s * 1.1 + 2.0) +
                            " s of wall time (stopped or wedged); --resume reruns it",
                        kWatchdogReason);
      report.watchdog.push_back(spec.id());
      progress.done(spec, Outcome::kTimeout);
      continue;
    }
    if (!fs::exists(path)) {
      // a worker stopped from outside (time limit, ctrl-c) leaves no record: resume reruns it
      if (!crashed(status)) {
        report.missing.push_back(spec.id());
        progress.done(spec, Outcome::kError);
        continue;
      }
      record_crash(ctx, spec, o.out_dir, status);
    }
    const Outcome outcome = outcome_of(path);
    if (outcome == Outcome::kError) report.errors.push_back(spec.id());
    progress.done(spec, outcome);
  }
  return report;
}

// checks the scenario (and its urdf) before any worker starts or anything is written
SweepContext make_context(const Experiment& e) {
  const std::string scenario_text = read_text(e.scenario);
  const Scenario probe = parse_scenario(scenario_text, e.scenario, e.overrides);
  SweepContext ctx{e, {{e.scenario, scenario_text}}, load_urdf(probe.robot.urdf), ""};
  for (const Factor& f : e.factors) {
    for (const std::string& path : f.scenarios) {
      if (path.empty() || ctx.scenario_text.count(path)) continue;
      ctx.scenario_text[path] = read_text(path);
      // one experiment, one robot: the model is loaded once, before the workers fork
      const Scenario own = parse_scenario(ctx.scenario_text[path], path, e.overrides);
      if (fs::weakly_canonical(own.robot.urdf) != fs::weakly_canonical(probe.robot.urdf)) {
        throw Error(located(e.source, 0,
                            "variant scenario " + path + " uses another urdf (" + own.robot.urdf +
                                "); an experiment runs one robot"));
      }
    }
  }
  ctx.hash = experiment_hash(e, scenario_texts(e), read_text(probe.robot.urdf));
  return ctx;
}

bool is_symlink(const std::string& path) {
  std::error_code ec;
  return fs::is_symlink(fs::symlink_status(path, ec));
}

// the records stay inside the output directory: a symlinked trials/ is refused, and so is a
// symlink on the default path out/NAME (a link given as --out is the user's choice)
void check_no_links(const SweepOptions& o) {
  if (!o.out_given) {
    fs::path partial;
    for (const auto& part : fs::path(o.out_dir)) {
      partial /= part;
      if (is_symlink(partial.string()))
        throw Error(located(partial.string(), 0,
                            "is a symbolic link; name it with --out to write through it"));
    }
  }
  if (is_symlink(o.out_dir + "/trials"))
    throw Error(located(o.out_dir + "/trials", 0,
                        "is a symbolic link; the records must stay inside the output directory"));
}

// refuses a foreign or busy directory, then readies it; the lock lives as long as the result
std::unique_ptr<DirLock> open_dir(const SweepContext& ctx, const SweepOptions& o) {
  check_no_links(o);
  if (o.refuse_foreign) check_foreign(o.out_dir, ctx.hash);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec) throw Error(located(o.out_dir, 0, "cannot make the output directory"));
  auto lock = std::make_unique<DirLock>(o.out_dir);
  prepare_dir(o.out_dir);
  if (o.resume) check_resumable(o.out_dir, ctx.hash);
  write_meta(ctx, o.out_dir);
  return lock;
}

}  // namespace

SweepReport run_trials(const Experiment& e, const std::vector<TrialSpec>& specs,
                       const SweepOptions& o) {
  const SweepContext ctx = make_context(e);
  const auto lock = open_dir(ctx, o);
  SweepReport report = run_pool(ctx, pending_trials(specs, o, ctx.hash), o, lock->fd());
  report.hash = ctx.hash;
  return report;
}

std::vector<TrialSpec> shard_of(const std::vector<TrialSpec>& specs, const Shard& shard) {
  std::vector<TrialSpec> mine;
  for (const auto& spec : specs) {
    if (spec.index % shard.count == shard.index) mine.push_back(spec);
  }
  return mine;
}

SweepReport run_sweep(const Experiment& e, const SweepOptions& o) {
  return run_trials(e, expand_trials(e), o);
}

namespace {

constexpr long kMaxShards = 1000000;

// a whole number of at most 7 digits, or -1
long small_number(const std::string& t) {
  if (t.empty() || t.size() > 7 || t.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stol(t);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const long i = slash == std::string::npos ? -1 : small_number(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : small_number(text.substr(slash + 1));
  if (i < 0 || n < 1 || n > kMaxShards || i >= n)
    throw Error("--shard " + text + ": error: expected I/N with 0 <= I < N <= 1000000");
  return Shard{static_cast<int>(i), static_cast<int>(n)};
}

namespace {

bool env_int(const char* name, long& out) {
  const char* v = std::getenv(name);
  if (!v || !*v) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(v, &end, 10);
  if (*end != '\0' || errno == ERANGE || out < -kMaxShards || out > kMaxShards)
    throw Error(std::string("environment: error: ") + name + "='" + v +
                "' is not an integer within +-1000000");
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
  if (count < 1 || count > kMaxShards || id < 0 || id >= count) {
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
