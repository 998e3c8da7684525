#pragma once
// golden files: a stored copy that a refactor must reproduce byte for byte (tests only).
// AMOSCLIMB_UPDATE_GOLDEN=1 rewrites the stored copy instead of comparing.
#include <cstdint>
#include <string>
#include <vector>

namespace amosclimb::test {

// fnv-1a 64 over the ieee bytes of the values
std::uint64_t hash_doubles(const std::vector<double>& values);

// the stored text of tests/golden/NAME ("" if absent)
std::string read_golden(const std::string& name);
// true when the run should rewrite the golden files
bool updating_golden();
void write_golden(const std::string& name, const std::string& text);

}  // namespace amosclimb::test
