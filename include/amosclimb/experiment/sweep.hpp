#pragma once
// the batch runner: trials in forked worker processes (one world per process, so ode's
// process-wide state never mixes trials), one atomically written record per trial.
#include <map>
#include <string>
#include <vector>

#include "amosclimb/experiment/experiment.hpp"
#include "amosclimb/experiment/outcome.hpp"

namespace amosclimb {

struct Shard {
  int index = 0;  // 0-based
  int count = 1;
};

struct SweepOptions {
  std::string out_dir;
  int jobs = 0;  // 0: all cores
  bool resume = false;
  Shard shard;
  bool progress = true;
};

// one finished trial as stored in DIR/trials/ID.json
struct TrialRecord {
  std::string id;
  int index = 0;
  double height_m = 0.0;
  int trial = 0;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kTimeout;
  std::string message;
  std::string reason;
  double time_to_climb_s = -1.0;
  double max_pitch_deg = 0.0;
  double max_backbone_deg = 0.0;
  double com_elevation_m = 0.0;
  double max_torque_ratio = 0.0;
  std::string max_torque_joint;
  double max_stop_torque_ratio = 0.0;
  double max_joint_power_w = 0.0;
  double max_drive_power_w = 0.0;
  double foot_friction_p95 = 0.0;
  double foot_friction_max = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  std::vector<double> final_pose;
  std::vector<std::string> overrides;
  std::string config_hash;
  std::string version;
};

struct HeightSummary {
  double height_m = 0.0;
  int trials = 0;
  int successes = 0;
  double rate = 0.0;
  double wilson_lo = 0.0, wilson_hi = 1.0;
  std::map<std::string, int> outcomes;
  double paper_rate = 1.0;
};

struct SweepSummary {
  std::string experiment;
  std::string config_hash;
  std::vector<HeightSummary> heights;
};

// the hash of everything that decides a trial: experiment, scenario and urdf texts
std::string experiment_hash(const Experiment& e, const std::string& scenario_text,
                            const std::string& urdf_text);
// the same, reading the experiment's scenario and its urdf from disk
std::string experiment_hash(const Experiment& e);

// runs the experiment's share of trials; returns the number of trials that ran now
int run_sweep(const Experiment& e, const SweepOptions& o);

// the shard from --shard or the scheduler's array variables (slurm, kubernetes, aws batch)
Shard shard_from_environment(int explicit_count);
Shard parse_shard(const std::string& text);

std::vector<TrialRecord> read_records(const std::vector<std::string>& dirs);
SweepSummary summarize(const std::vector<TrialRecord>& records, const std::string& experiment,
                       const std::string& hash);
// writes DIR/summary.json and DIR/summary.csv atomically
void write_summary(const SweepSummary& s, const std::string& dir);
std::string summary_table(const SweepSummary& s);
SweepSummary read_summary(const std::string& path);

// json for records (json/records.cpp)
std::string record_to_json(const TrialRecord& r);
TrialRecord record_from_json(const std::string& text, const std::string& source);
std::string summary_to_json(const SweepSummary& s);

// DIR/sweep.json: what a sweep directory was made from
struct SweepMeta {
  std::string experiment;  // absolute paths
  std::string scenario;
  std::string config_hash;
  std::string version;
};
SweepMeta read_sweep_meta(const std::string& dir);
std::string sweep_meta_to_json(const SweepMeta& m);

// writes text to path through path.tmp and a rename
void write_atomically(const std::string& path, const std::string& text);

}  // namespace amosclimb
