// amosclimb: the command line. setup errors print one line and exit 2.
#include <iostream>
#include <vector>

#include "amosclimb/core/error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"amosclimb: AMOS II reactive climbing simulator"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, amosclimb::cli::Action>> actions;
  const auto add = [&](amosclimb::cli::Action (*f)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    auto action = f(app);
    actions.emplace_back(app.get_subcommands({})[before], action);
  };
  add(amosclimb::cli::add_model_command);
  add(amosclimb::cli::add_run_command);
  add(amosclimb::cli::add_sweep_command);
  add(amosclimb::cli::add_merge_command);
  add(amosclimb::cli::add_check_command);
  add(amosclimb::cli::add_render_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "amosclimb: error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
  } catch (const amosclimb::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "amosclimb: error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
