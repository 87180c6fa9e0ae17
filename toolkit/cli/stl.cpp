// `sharp stl`: the STL common block as the one table defines it (docs/stl.md): the cells with their
// scales and 1819A addresses, one cell, or the 1819A include the listings assemble with.
#include <charconv>
#include <fstream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "avionics-fixed/stl.hpp"
#include "cli/commands.hpp"
#include "common/common_block.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

using nlohmann::json;

std::string octal(std::uint32_t address) { return fmt::format("{:06o}", address); }

std::string cells_text(const common::CellSpec& c) {
  return c.is_array() ? fmt::format("{}-{}", c.cell, c.cell + c.count - 1) : std::to_string(c.cell);
}

std::string scale_text(const common::CellSpec& c) { return c.scale_known ? common::scale_ratio(c) : "-"; }

json spec_json(const common::CellSpec& c) {
  return {{"name", c.name},
          {"label", c.label},
          {"cell", c.cell},
          {"count", c.count},
          {"scale_num", c.scale_num},
          {"scale_den", c.scale_den},
          {"scale_known", c.scale_known},
          {"unit", c.unit},
          {"lsb", c.lsb()},
          {"address", c.address},
          {"address_octal", octal(c.address)},
          {"address_from_report", c.address_from_report},
          {"description", c.description},
          {"evidence", c.evidence},
          {"alias_of", c.is_alias() ? json(c.alias_of) : json(nullptr)},
          {"alias_index", c.alias_index}};
}

json windows_json(const common::AddressPlan& plan) {
  json windows = json::array();
  for (const common::Window& w : plan.windows) windows.push_back({{"first", octal(w.first)}, {"last", octal(w.last)}});
  return windows;
}

json table_json(const common::CommonBlock& block) {
  json cells = json::array();
  for (const auto& c : block.cells()) cells.push_back(spec_json(c));
  json aliases = json::array();
  for (const auto& a : block.aliases()) aliases.push_back(spec_json(a));
  const common::AddressPlan& plan = block.plan();
  return {{"block", block.name()},
          {"array", block.declaration().array},
          {"size", block.size()},
          {"plan", {{"bank", plan.bank}, {"windows", windows_json(plan)}}},
          {"cells", cells},
          {"aliases", aliases}};
}

void print_row(const common::CellSpec& c) {
  fmt::print("{:<10} {:<20} {:<8} {:<7} {:<10} {:<9} {}\n", cells_text(c), common::display_name(c), c.label,
             octal(c.address), scale_text(c), c.unit, c.description);
}

void print_table(const common::CommonBlock& block) {
  fmt::print("COMMON /{}/ {}({}): {} cells and arrays, {} aliases; scale in counts per unit ('-': not given)\n",
             block.name(), block.declaration().array, block.size(), block.cells().size(), block.aliases().size());
  fmt::print("{:<10} {:<20} {:<8} {:<7} {:<10} {:<9} {}\n", "CELL", "NAME", "LABEL", "ADDRESS", "SCALE", "UNIT",
             "DESCRIPTION");
  for (const common::CellSpec* c : block.listing_order()) print_row(*c);
}

// A cell number, or a name, alias, element IDZG(5) or label; the element's number when it is one.
struct Found {
  const common::CellSpec* spec = nullptr;
  int cell = 0;
};

Found find(const common::CommonBlock& block, const std::string& what) {
  int number = 0;
  const auto [end, ec] = std::from_chars(what.data(), what.data() + what.size(), number);
  const bool is_number = ec == std::errc{} && end == what.data() + what.size();
  const common::CellSpec* spec = is_number ? block.covering(number) : block.find(what);
  if (spec == nullptr)
    throw Error(is_number ? fmt::format("no named cell of the {} common covers {}({})", block.name(),
                                        block.declaration().array, number)
                          : fmt::format("the {} common has no cell, alias or label '{}'", block.name(), what));
  if (is_number) return {spec, number};
  const std::size_t open = what.find('(');
  return {spec, open == std::string::npos ? spec->cell : spec->cell + std::stoi(what.substr(open + 1)) - 1};
}

void print_found(const common::CommonBlock& block, const Found& f, bool as_json) {
  const common::CellSpec& c = *f.spec;
  const std::uint32_t address = block.address(f.cell);
  if (as_json) {
    json j = spec_json(c);
    j["element_cell"] = f.cell;
    j["element_address"] = address;
    j["element_address_octal"] = octal(address);
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("name         {}\nlabel        {}\ncell         {}({})", common::display_name(c), c.label,
             block.declaration().array, cells_text(c));
  if (c.is_array()) fmt::print(", element {}({}) is cell {}", c.name, f.cell - c.cell + 1, f.cell);
  fmt::print("\naddress      {}{}\n", octal(address), c.address_from_report ? " (from the report)" : " (allocated)");
  if (!c.scale_known)
    fmt::print("scale        not given: counts\n");
  else if (c.unit == fixed::unit::discrete::symbol)
    fmt::print("scale        discrete: the word is the flag\n");
  else
    fmt::print("scale        {} counts per {} (one count is {:.9g} {})\n", scale_text(c), c.unit, c.lsb(), c.unit);
  fmt::print("description  {}\nevidence     {}\n", c.description, c.evidence);
}

void write_include(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out << stl::assembler_include();
  if (!out.flush()) throw Error(fmt::format("cannot write '{}'", path));
}

struct StlArgs {
  bool json = false;
  std::string include;
  std::string find;
};

void run_stl(const StlArgs& args) {
  const common::CommonBlock& block = stl::table();
  if (!args.include.empty()) return write_include(args.include);
  if (!args.find.empty()) return print_found(block, find(block, args.find), args.json);
  if (args.json) return fmt::print("{}\n", table_json(block).dump(2));
  print_table(block);
}

}  // namespace

void add_stl_command(CLI::App& app) {
  auto args = std::make_shared<StlArgs>();
  CLI::App* cmd = app.add_subcommand("stl", "the STL common block: cells, scales, 1819A addresses and include");
  cmd->add_flag("--json", args->json, "print as JSON");
  auto* include = cmd->add_option("--include", args->include, "write the 1819A include (EQUs) to this file");
  cmd->add_option("--find", args->find, "show one cell: a FORTRAN name, alias, element IDZG(5), label or cell number")
      ->excludes(include);
  cmd->callback([args] { run_stl(*args); });
}

}  // namespace sharp::cli
