#pragma once
// strict yaml: every key must be known, every value of the right type and range; errors
// name file:line:column and the dotted key. the only yaml-cpp users live in this folder.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "amosclimb/core/vec.hpp"

namespace amosclimb {

// what a document's reading saw: each key asked for, its type, default and value (for
// `amosclimb config` and the scenario reference)
struct KeyEntry {
  std::string path;
  std::string type;
  std::string fallback;  // the default, as yaml text ("" when there is none)
  std::string value;     // the effective value
  bool given = false;    // set in the file or by --set
};
using KeyLog = std::vector<KeyEntry>;

// shared by a document's maps: where errors point and what gets logged
struct ReadContext {
  std::string file;
  std::vector<std::string> sets;  // --set arguments, named in their errors
  KeyLog* log = nullptr;
};

class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string file, std::string path);
  StrictMap(const YAML::Node& node, std::shared_ptr<const ReadContext> context, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  // any uint64 exactly, written in decimal digits (no sign, fraction or exponent)
  std::uint64_t uint64(const std::string& key, std::uint64_t fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  StrictMap map(const std::string& key) const;  // an empty map when absent
  std::vector<YAML::Node> list(const std::string& key) const;
  YAML::Node raw(const std::string& key) const;  // the node itself, marked as used
  // a map found elsewhere (a list item), read with this map's file, --set and log
  StrictMap child(const YAML::Node& node, const std::string& path) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // checks that no unknown key remains
  void finish();
  const std::string& file() const { return context_->file; }
  std::string key_path(const std::string& key) const;
  // "file:line:col: " of a node (or "--set ARG: " for a value that came from --set)
  std::string location(const YAML::Node& n) const;

 private:
  YAML::Node value(const std::string& key) const;
  std::string where(const YAML::Node& n, const std::string& key = "") const;
  void log(const std::string& key, const char* type, const std::string& fallback,
           const std::string& value) const;
  std::string suggestion(const std::string& unknown) const;

  YAML::Node node_;
  std::shared_ptr<const ReadContext> context_;
  std::string path_;
  mutable std::set<std::string> used_;
  mutable std::set<std::string> known_;  // every key asked for, present or not
};

// shortest round-trip text of a number
std::string yaml_number(double v);

// a whole text file; a file that cannot be read is "PATH: error: cannot open the WHAT file"
std::string read_text_file(const std::string& path, const std::string& what);
// parses a file, turning yaml-cpp's errors into amosclimb::Error with file:line
YAML::Node load_yaml_file(const std::string& path);
YAML::Node parse_yaml_text(const std::string& text, const std::string& path);
// applies "a.b.c=value" overrides to a document (value parsed as yaml)
void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);
// the logged defaults written into a document that lacks them (for `amosclimb config`)
void fill_defaults(YAML::Node& root, const KeyLog& log);

}  // namespace amosclimb
