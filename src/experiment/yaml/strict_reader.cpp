#include "strict_reader.hpp"

#include <cmath>
#include <sstream>

#include "amosclimb/core/error.hpp"

namespace amosclimb {

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw Error(where(node_) + "error: '" + (path_.empty() ? "document" : path_) +
                "' must be a mapping");
  }
}

std::string StrictMap::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file_ + ": ";  // made by --set
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

std::string StrictMap::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void StrictMap::fail(const std::string& key, const std::string& message) const {
  const YAML::Node v = has(key) ? node_[key] : node_;
  throw Error(where(v) + "error: '" + key_path(key) + "' " + message);
}

bool StrictMap::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node StrictMap::value(const std::string& key) const {
  used_.insert(key);
  return node_[key];
}

double StrictMap::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = value(key);
  double d = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, d)) fail(key, "must be a number");
  if (!std::isfinite(d)) fail(key, "must be finite");
  return d;
}

double StrictMap::positive(const std::string& key, double fallback) const {
  const double d = number(key, fallback);
  if (has(key) && !(d > 0)) fail(key, "must be positive");
  return d;
}

double StrictMap::non_negative(const std::string& key, double fallback) const {
  const double d = number(key, fallback);
  if (has(key) && !(d >= 0)) fail(key, "must not be negative");
  return d;
}

int StrictMap::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = value(key);
  int i = 0;
  if (!v.IsScalar() || !YAML::convert<int>::decode(v, i)) fail(key, "must be an integer");
  return i;
}

bool StrictMap::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = value(key);
  bool b = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b)) fail(key, "must be true or false");
  return b;
}

std::string StrictMap::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = value(key);
  if (!v.IsScalar()) fail(key, "must be a string");
  return v.Scalar();
}

std::string StrictMap::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) const {
  const std::string t = text(key, fallback);
  for (const auto& a : allowed) {
    if (a == t) return t;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "must be one of " + list + " (got '" + t + "')");
}

Vec3 StrictMap::vec3(const std::string& key, const Vec3& fallback) const {
  if (!has(key)) return fallback;
  const auto v = numbers(key);
  if (v.size() != 3) fail(key, "must be a list of 3 numbers");
  return Vec3(v[0], v[1], v[2]);
}

std::vector<double> StrictMap::numbers(const std::string& key) const {
  std::vector<double> out;
  if (!has(key)) return out;
  const YAML::Node v = value(key);
  if (!v.IsSequence()) fail(key, "must be a list of numbers");
  for (const auto& item : v) {
    double d = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, d) || !std::isfinite(d)) {
      throw Error(where(item) + "error: '" + key_path(key) + "' must hold finite numbers");
    }
    out.push_back(d);
  }
  return out;
}

StrictMap StrictMap::map(const std::string& key) const {
  if (!has(key)) return StrictMap(YAML::Node(), file_, key_path(key));
  return StrictMap(value(key), file_, key_path(key));
}

std::vector<YAML::Node> StrictMap::list(const std::string& key) const {
  std::vector<YAML::Node> out;
  if (!has(key)) return out;
  const YAML::Node v = value(key);
  if (!v.IsSequence()) fail(key, "must be a list");
  for (const auto& item : v) out.push_back(item);
  return out;
}

void StrictMap::finish() {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) {
      throw Error(where(kv.first) + "error: unknown key '" + key_path(k) + "'");
    }
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(located(path, 0, "cannot open the file"));
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                std::to_string(e.mark.column + 1) + ": error: " + e.msg);
  }
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                std::to_string(e.mark.column + 1) + ": error: " + e.msg);
  }
}

void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error("--set " + o + ": error: expected KEY=VALUE");
    const std::string key = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw Error("--set " + o + ": error: " + e.msg);
    }
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    // walk down by copies of the handles (yaml-cpp nodes are references)
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (next && !next.IsNull() && !next.IsMap())
        throw Error("--set " + o + ": error: '" + parts[i] + "' is not a mapping");
      if (!next || next.IsNull()) chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(chain.back()[parts[i]]);
    }
    chain.back()[parts.back()] = value;
  }
}

}  // namespace amosclimb
