// benchmark (not a test): summary.json, summary.csv and trials.csv for N trial records.
// usage: bench_results [N]   (prints the time to summarise and write, and to read them back)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "amosclimb/experiment/results.hpp"
#include "amosclimb/experiment/sweep.hpp"

using namespace amosclimb;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// records of a 100-cell experiment with drawn values, as a sweep writes them
std::vector<TrialRecord> make_records(int n) {
  std::vector<TrialRecord> records;
  for (int i = 0; i < n; ++i) {
    TrialRecord r;
    r.index = i;
    r.trial = i / 100;
    r.id = "h0." + std::to_string(100 + i % 100) + "_t" + std::to_string(r.trial);
    r.seed = 1000003ULL * i;
    r.cell = {{kHeightKey, number_text(0.1 + (i % 100) * 1e-3)}};
    r.drawn = {{"robot.start.x", number_text(0.001 * (i % 7))}, {"scale.mass", "1.03"}};
    r.height_m = 0.1 + (i % 100) * 1e-3;
    r.result.outcome = i % 3 ? Outcome::kClimbed : Outcome::kStuck;
    r.result.time_to_climb_s = i % 3 ? 50.0 + i % 17 : -1.0;
    r.result.final_pose = {1, 0, 0.2, 1, 0, 0, 0};
    r.result.max_torque_joint = "R1_CTr";
    r.config_hash = "0123456789abcdef";
    r.version = AMOSCLIMB_VERSION;
    records.push_back(r);
  }
  return records;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const auto dir = std::filesystem::temp_directory_path() / "amosclimb_bench_results";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "trials");
  const auto records = make_records(n);
  for (const auto& r : records)
    write_atomically((dir / "trials" / (r.id + ".json")).string(), record_to_json(r));

  auto t0 = std::chrono::steady_clock::now();
  const SweepSummary s = summarize(records, "bench", "0123456789abcdef");
  const double summarise_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  write_results(s, records, dir.string());
  const double write_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const auto back = read_records({dir.string()});
  const double read_s = seconds_since(t0);
  std::printf(
      "%d records, %zu cells: summarise %.3f s, write summary.json + summary.csv + "
      "trials.csv %.3f s, read %zu records back %.3f s\n",
      n, s.cells.size(), summarise_s, write_s, back.size(), read_s);
  std::filesystem::remove_all(dir);
  return 0;
}
