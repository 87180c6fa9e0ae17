// `sharp asm` and `sharp disasm`: the 1819A assembler and disassembler (docs/assembler.md).
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "asm/assembler.hpp"
#include "asm/disassembler.hpp"
#include "asm/listing.hpp"
#include "cli/commands.hpp"
#include "image/image_io.hpp"

namespace sharp::cli {
namespace {

using nlohmann::json;

json counts_json(const image::WordCounts& n) {
  return {{"code", n.code}, {"constant", n.constant}, {"data", n.data}, {"total", n.total()}};
}

json image_json(const image::Image& im, const isa::MachineConfig& machine) {
  json symbols = json::array();
  for (const auto& s : im.symbols)
    symbols.push_back({{"name", s.name}, {"value", s.value}, {"kind", image::name_of(s.kind)}});
  const assembler::CoreSize size = assembler::core_size(im, machine);
  json routines = json::array();
  for (const auto& r : size.routines)
    routines.push_back({{"name", r.name},
                        {"entry", r.entry},
                        {"last", r.last},
                        {"words", counts_json({r.code_words, r.constant_words, r.data_words})}});
  json banks = json::array();
  for (const auto& b : size.banks)
    banks.push_back({{"bank", b.bank}, {"words", counts_json(b.words)}, {"capacity", b.capacity}});
  return {{"words", im.words.size()},
          {"symbols", symbols},
          {"routines", routines},
          {"outside_routines", counts_json(size.outside)},
          {"banks", banks},
          {"memory_words", size.memory_words}};
}

json diagnostics_json(const std::vector<SourceError>& errors) {
  json list = json::array();
  for (const SourceError& e : errors)
    list.push_back({{"file", e.pos().file},
                    {"line", e.pos().line},
                    {"column", e.pos().column},
                    {"message", e.message()}});
  return list;
}

// Writes to the named file, or to standard output for "-".
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path == "-") return write(std::cout);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(fmt::format("cannot write '{}'", path));
  write(out);
  if (!out.flush()) throw Error(fmt::format("cannot write '{}'", path));
}

struct AsmArgs {
  std::vector<std::string> files;
  std::string image;
  std::string listing;
  std::vector<std::string> include_dirs;
  bool json = false;
};

void run_asm(const AsmArgs& args) {
  assembler::Options options;
  for (const auto& dir : args.include_dirs) options.include_dirs.emplace_back(dir);
  std::vector<std::filesystem::path> files(args.files.begin(), args.files.end());
  assembler::Assembly result;
  try {
    result = assembler::assemble(files, options);
  } catch (const assembler::AssemblyError& e) {
    if (args.json) std::cout << json{{"ok", false}, {"errors", diagnostics_json(e.diagnostics())}}.dump(2) << '\n';
    for (const SourceError& d : e.diagnostics())
      std::cerr << d.pos().str() << ": error: " << d.message() << '\n';
    throw Error(fmt::format("{} error{} in the assembly; nothing written", e.diagnostics().size(),
                            e.diagnostics().size() == 1 ? "" : "s"));
  }
  if (!args.image.empty()) image::save(result.image, args.image);
  if (!args.listing.empty())
    write_output(args.listing, [&](std::ostream& out) {
      assembler::print_listing(out, result.listing, result.image, options.machine);
    });
  if (args.json) {
    json summary = image_json(result.image, options.machine);
    summary["ok"] = true;
    std::cout << summary.dump(2) << '\n';
  } else if (args.listing != "-") {
    assembler::print_core_size(std::cout, assembler::core_size(result.image, options.machine));
  }
}

struct DisasmArgs {
  std::string image;
  bool json = false;
  bool source = false;
};

void run_disasm(const DisasmArgs& args) {
  const isa::MachineConfig machine;
  const image::Image im = image::load(args.image);
  const std::vector<assembler::ListingLine> lines = assembler::disassemble(im, machine);
  if (args.source) return assembler::print_source(std::cout, lines);
  if (!args.json) return assembler::print_listing(std::cout, lines, im, machine);
  json out = image_json(im, machine);
  json listing = json::array();
  for (const auto& line : lines) {
    json entry = {{"text", line.text}};
    if (line.address) entry["address"] = *line.address;
    if (line.word) entry["word"] = line.word->bits();
    listing.push_back(std::move(entry));
  }
  out["lines"] = std::move(listing);
  std::cout << out.dump(2) << '\n';
}

}  // namespace

void add_asm_commands(CLI::App& app) {
  auto args = std::make_shared<AsmArgs>();
  auto* asm_cmd = app.add_subcommand("asm", "assemble 1819A listings into a memory image");
  asm_cmd->add_option("files", args->files, "source files, assembled in order as one program")
      ->required();
  asm_cmd->add_option("-o,--output", args->image, "write the memory image here");
  asm_cmd->add_option("--listing", args->listing, "write the listing here ('-' for standard output)");
  asm_cmd->add_option("-I,--include-dir", args->include_dirs, "search here for INCLUDE files");
  asm_cmd->add_flag("--json", args->json, "print the summary (or the errors) as JSON");
  asm_cmd->callback([args] { run_asm(*args); });

  auto dargs = std::make_shared<DisasmArgs>();
  auto* disasm = app.add_subcommand("disasm", "list a memory image as 1819A source");
  disasm->add_option("image", dargs->image, "memory image (sharp asm -o)")->required();
  disasm->add_flag("--source", dargs->source, "print only the source, ready to assemble again");
  disasm->add_flag("--json", dargs->json, "print the listing lines, symbols and sizes as JSON");
  disasm->callback([dargs] { run_disasm(*dargs); });
}

}  // namespace sharp::cli
