#pragma once
// Each subcommand group of `sharp` adds itself to the application here; main() calls them in order.
#include <CLI/CLI.hpp>

namespace sharp::cli {

void add_demo_command(CLI::App& app);

}  // namespace sharp::cli
