// a sweep directory's records checked against the plan: what --resume keeps, what it moves
// aside and reruns, and whether a summary may be written.
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "amosclimb/core/error.hpp"
#include "amosclimb/core/file_text.hpp"
#include "amosclimb/experiment/sweep.hpp"

namespace fs = std::filesystem;

namespace amosclimb {
namespace {

std::string record_path(const std::string& dir, const std::string& id) {
  return dir + "/trials/" + id + ".json";
}

// "" when the record is the planned trial's, else what differs
std::string mismatch(const TrialRecord& r, const TrialSpec& spec, const std::string& hash) {
  if (r.id != spec.id()) return "its id '" + r.id + "' is not its file name";
  if (r.index != spec.index || r.trial != spec.trial)
    return "its index or trial number is not the plan's";
  if (r.seed != spec.seed) return "its seed is not the plan's " + std::to_string(spec.seed);
  if (!same_values(r.cell, spec.cell.values)) return "its cell is not the plan's";
  if (!hash.empty() && r.config_hash != hash)
    return "it was made with another configuration (hash " + r.config_hash + ")";
  return "";
}

}  // namespace

std::string check_record(const std::string& dir, const TrialSpec& spec, const std::string& hash,
                         TrialRecord* out) {
  const std::string path = record_path(dir, spec.id());
  try {
    const std::string text =
        read_file_bounded(path, "the trial record", 16u << 20, "not a trial record");
    const TrialRecord r = record_from_json(text, path);
    const std::string why = mismatch(r, spec, hash);
    if (!why.empty()) return why;
    if (out) *out = r;
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

void reject_record(const std::string& dir, const std::string& id, const std::string& reason) {
  const std::string rejected = dir + "/trials/rejected";
  std::error_code ec;
  fs::create_directories(rejected, ec);
  // a record rejected twice keeps both: the later one is numbered
  std::string target = rejected + "/" + id + ".json";
  for (int n = 1; fs::exists(target, ec) && n < 1000; ++n)
    target = rejected + "/" + id + "." + std::to_string(n) + ".json";
  if (ec || std::rename(record_path(dir, id).c_str(), target.c_str()) != 0)
    throw Error(located(
        record_path(dir, id), 0,
        std::string("cannot move the rejected record aside (") + std::strerror(errno) + ")"));
  write_atomically(target + ".reason", reason + "\n");
}

std::vector<TrialRecord> planned_records(const std::vector<std::string>& dirs,
                                         const std::vector<TrialSpec>& specs,
                                         const std::string& hash) {
  std::vector<TrialRecord> records;
  std::vector<std::string> missing;
  std::string first_reason;
  for (const auto& spec : specs) {
    std::string why = "no record";
    for (const auto& dir : dirs) {
      if (!fs::exists(record_path(dir, spec.id()))) continue;
      TrialRecord r;
      why = check_record(dir, spec, hash, &r);
      if (why.empty()) {
        records.push_back(r);
        break;
      }
    }
    if (why.empty()) continue;
    if (first_reason.empty() && why != "no record") first_reason = spec.id() + ": " + why;
    missing.push_back(spec.id());
  }
  if (missing.empty()) return records;
  std::string list;
  for (size_t i = 0; i < missing.size() && i < 5; ++i) list += (i ? ", " : "") + missing[i];
  if (missing.size() > 5) list += ", ...";
  throw Error(located(dirs.front(), 0,
                      std::to_string(missing.size()) + " of " + std::to_string(specs.size()) +
                          " planned trials have no valid record (" + list + ")" +
                          (first_reason.empty() ? "" : "; " + first_reason) +
                          "; no summary written, --resume reruns them"));
}

}  // namespace amosclimb
