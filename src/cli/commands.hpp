#pragma once
// the subcommands; each registers its options on the app and runs when chosen.
#include <CLI/CLI.hpp>
#include <functional>

namespace amosclimb::cli {

using Action = std::function<int()>;

Action add_model_command(CLI::App& app);
Action add_run_command(CLI::App& app);
Action add_sweep_command(CLI::App& app);
Action add_merge_command(CLI::App& app);
Action add_check_command(CLI::App& app);
Action add_render_command(CLI::App& app);
Action add_compare_command(CLI::App& app);
Action add_limit_command(CLI::App& app);
Action add_config_command(CLI::App& app);
Action add_bench_command(CLI::App& app);

}  // namespace amosclimb::cli
