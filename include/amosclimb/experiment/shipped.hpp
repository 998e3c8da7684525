#pragma once
// the scenarios, experiments and model shipped in PREFIX/share/amosclimb/ (the build tree has
// the same layout): bare names such as `step_13cm` or `paper_sweep` resolve against them.
#include <string>

namespace amosclimb {

// $AMOSCLIMB_DATA_DIR, else what set_data_dir gave, else BINARY/../share/amosclimb
std::string data_dir();
// the python package names its own (the interpreter is not the amosclimb binary)
void set_data_dir(const std::string& dir);
// `name` itself when it is a file; a bare name (no '/') found as
// data_dir()/KIND/NAME[.yaml]; otherwise `name` unchanged (the reader then says it is missing)
std::string shipped_path(const std::string& name, const std::string& kind);

}  // namespace amosclimb
