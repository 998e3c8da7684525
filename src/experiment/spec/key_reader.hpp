#pragma once
// the key table read through the strict reader: a section's rows into the scenario, and the
// renamed keys moved to their new names.
#include <string>
#include <vector>

#include "amosclimb/experiment/scenario.hpp"
#include "strict_reader.hpp"

namespace amosclimb {

// reads every row of the table directly under `section` ("world.contact") into s, each with its
// member's current value as the default, each checked against its range
void read_keys(StrictMap& m, const std::string& section, Scenario& s);

// moves each renamed key of the document to its new name; one warning line per key moved,
// "FILE:LINE:COL: warning: ..." (the caller prints them once the document has been read)
void move_renamed_keys(YAML::Node& root, const std::string& file,
                       std::vector<std::string>& warnings);

}  // namespace amosclimb
