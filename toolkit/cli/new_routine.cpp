// `sharp new-routine NAME --cell ... --after ROUTINE`: scaffolds a routine in its three forms into the
// source tree, registered and called by STLEXC, with its cells, test and docs page (docs/new-routine.md).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "scaffold/scaffold.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

struct NewRoutineOptions {
  scaffold::Request request;
  std::vector<std::string> cells;
  std::string root;
};

// --root, else the tree holding the working directory, else the one holding the binary (build/<preset>/...).
std::filesystem::path source_root(const std::string& given) {
  if (!given.empty()) return given;
  if (const auto root = scaffold::find_root(std::filesystem::current_path())) return *root;
  std::error_code ec;
  if (const auto root = scaffold::find_root(std::filesystem::read_symlink("/proc/self/exe", ec).parent_path()))
    return *root;
  throw Error("no SHARP source tree holds the working directory or the sharp binary: give --root DIR");
}

void run(NewRoutineOptions& o) {
  for (const std::string& text : o.cells) o.request.cells.push_back(scaffold::parse_cell(text));
  const scaffold::SourceTree tree(source_root(o.root));
  const scaffold::Plan plan = scaffold::plan(o.request, tree);
  const scaffold::Written written = scaffold::write(plan, tree);
  fmt::print("{} added after {} in {} (listing at bank {} {:05o}):\n", plan.name, plan.after, tree.root().string(),
             plan.bank, plan.origin);
  for (const std::string& file : written.created) fmt::print("  created  {}\n", file);
  for (const std::string& file : written.changed) fmt::print("  changed  {}\n", file);
  fmt::print("rebuild (cmake --build), then: ctest -R '{}:' and sharp equiv {}\n", plan.name, plan.name);
}

}  // namespace

void add_new_routine_command(CLI::App& app) {
  auto options = std::make_shared<NewRoutineOptions>();
  auto* cmd = app.add_subcommand("new-routine", "scaffold a routine in its three forms into the source tree");
  cmd->add_option("name", options->request.name, "the routine's FORTRAN name (1-6 capitals and digits)")->required();
  cmd->add_option("--cell", options->cells,
                  "NAME:role[:scale:unit][:low:high], role input, output or state; scale N or N/D counts per unit "
                  "(an existing cell: NAME:input[:low:high])")
      ->required();
  cmd->add_option("--after", options->request.after, "the routine STLEXC calls it after")->required();
  cmd->add_option("--bank", options->request.bank, "the listing's bank (the STL common's, 1)");
  cmd->add_option("--first-cell", options->request.first_cell, "the cell number of the first new cell (default: the highest free run up to 1600)");
  cmd->add_option("--description", options->request.description, "one line saying what the routine does");
  cmd->add_option("--root", options->root, "the source tree (default: the one holding the working directory or the binary)");
  cmd->callback([options] { run(*options); });
}

}  // namespace sharp::cli
