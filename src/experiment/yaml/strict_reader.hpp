#pragma once
// strict yaml: every key must be known, every value of the right type and range; errors
// name file:line:column and the dotted key. the only yaml-cpp users live in this folder.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "amosclimb/core/vec.hpp"

namespace amosclimb {

class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  StrictMap map(const std::string& key) const;  // an empty map when absent
  std::vector<YAML::Node> list(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // checks that no unknown key remains
  void finish();
  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node value(const std::string& key) const;
  std::string where(const YAML::Node& n) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// parses a file, turning yaml-cpp's errors into amosclimb::Error with file:line
YAML::Node load_yaml_file(const std::string& path);
YAML::Node parse_yaml_text(const std::string& text, const std::string& path);
// applies "a.b.c=value" overrides to a document (value parsed as yaml)
void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);

}  // namespace amosclimb
