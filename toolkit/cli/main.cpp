#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "support/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"SHARP: one avionics routine in float, scaled-integer and 1819A assembly, in one loop"};
  app.require_subcommand(1);
  sharp::cli::add_demo_command(app);
  sharp::cli::add_asm_commands(app);
  sharp::cli::add_isa_command(app);
  sharp::cli::add_emu_command(app);
  sharp::cli::add_debug_command(app);
  sharp::cli::add_trim_command(app);
  sharp::cli::add_stl_command(app);
  sharp::cli::add_new_routine_command(app);
  sharp::cli::add_compare_command(app);
  sharp::cli::add_run_commands(app);
  sharp::cli::add_equiv_commands(app);
  sharp::cli::add_bench_command(app);
  sharp::cli::add_budget_command(app);
  sharp::cli::add_montecarlo_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sharp::cli::ExitStatus& e) {
    return e.status;
  } catch (const sharp::Error& e) {
    std::cerr << "sharp: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sharp: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
