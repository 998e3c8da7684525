// a yaml document as dotted keys and scalar texts, to say what differs between two runs.
#include <yaml-cpp/yaml.h>

#include "amosclimb/experiment/compare.hpp"

namespace amosclimb {
namespace {

void flatten(const YAML::Node& n, const std::string& prefix, Values& out) {
  if (n.IsMap()) {
    for (const auto& kv : n)
      flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(),
              out);
  } else if (n.IsSequence()) {
    bool scalars = true;
    for (const auto& item : n) scalars = scalars && item.IsScalar();
    if (scalars) {
      std::string text = "[";
      for (size_t i = 0; i < n.size(); ++i) text += (i ? ", " : "") + n[i].Scalar();
      out.emplace_back(prefix, text + "]");
      return;
    }
    for (size_t i = 0; i < n.size(); ++i)
      flatten(n[i], prefix + "[" + std::to_string(i) + "]", out);
  } else if (n.IsScalar()) {
    out.emplace_back(prefix, n.Scalar());
  }
}

}  // namespace

Values flatten_yaml(const std::string& text) {
  Values out;
  try {
    flatten(YAML::Load(text), "", out);
  } catch (const YAML::Exception&) {
    out.clear();
  }
  return out;
}

}  // namespace amosclimb
