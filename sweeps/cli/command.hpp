#pragma once
// One subcommand of `erosion`: it declares its arguments on the CLI11 app and,
// when the user chose it, runs and returns the exit code. main.cpp adds every
// command of make_commands() and dispatches to the one chosen.
#include <CLI/CLI.hpp>
#include <memory>
#include <vector>

namespace erosion::cli {

class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand (and the variables its options write to) to app.
  virtual CLI::App* add_to(CLI::App& app) = 0;
  virtual int run() = 0;
};

// Each in its own cmd_*.cpp.
std::unique_ptr<Command> make_validate_command();
std::unique_ptr<Command> make_expand_command();
std::unique_ptr<Command> make_plan_command();
std::unique_ptr<Command> make_run_command();
std::unique_ptr<Command> make_reduce_command();
std::unique_ptr<Command> make_table_command();
std::unique_ptr<Command> make_fit_command();
std::unique_ptr<Command> make_export_command();
std::unique_ptr<Command> make_plot_command();
std::unique_ptr<Command> make_material_path_command();

// In the order `erosion --help` lists them.
inline std::vector<std::unique_ptr<Command>> make_commands() {
  std::vector<std::unique_ptr<Command>> out;
  out.push_back(make_validate_command());
  out.push_back(make_expand_command());
  out.push_back(make_plan_command());
  out.push_back(make_run_command());
  out.push_back(make_reduce_command());
  out.push_back(make_table_command());
  out.push_back(make_fit_command());
  out.push_back(make_export_command());
  out.push_back(make_plot_command());
  out.push_back(make_material_path_command());
  return out;
}

}  // namespace erosion::cli
