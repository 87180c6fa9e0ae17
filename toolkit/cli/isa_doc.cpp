// `sharp isa`: the ISA reference, generated from the one instruction table and the machine
// configuration's defaults. docs/isa.md embeds the `--markdown` output; a test keeps them equal.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "isa/isa.hpp"
#include "isa/machine.hpp"

namespace sharp::cli {
namespace {

using Row = std::vector<std::string>;

struct Table {
  std::string title;
  Row header;
  std::vector<Row> rows;
};

std::string octal2(unsigned v) { return fmt::format("{:02o}", v); }

std::string_view bank_name(isa::Bank b) {
  switch (b) {
    case isa::Bank::program: return "program";
    case isa::Bank::data: return "data";
    case isa::Bank::unused: return "";
  }
  return "?";
}

std::string timing(const isa::Instruction& in) {
  return in.shift_timing ? fmt::format("{} + 2⌊k/4⌋", in.micros) : std::to_string(in.micros);
}

Table instruction_table(bool format_iii) {
  Table t;
  t.title = format_iii ? "Format III (f = 50): minor code m in bits 11-6, k in bits 5-0"
                       : "Instructions (f ≠ 50): function code f in bits 17-12, y in bits 11-0";
  t.header = {format_iii ? "m" : "f", "mnemonic", "1219 spelling", "operand", "B-indexed", "bank",
              "µs", "basis", "operation"};
  for (const isa::Instruction& in : isa::table()) {
    if ((in.minor >= 0) != format_iii) continue;
    const unsigned code = format_iii ? static_cast<unsigned>(in.minor) : in.f;
    t.rows.push_back({octal2(code), std::string(in.mnemonic), std::string(in.alias),
                      std::string(isa::operand_name(in.operand)), in.indexed ? "yes" : "",
                      std::string(bank_name(in.bank)), timing(in), std::string(isa::basis_name(in.basis)),
                      std::string(in.description)});
  }
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const Row& a, const Row& b) { return a[0] < b[0]; });
  return t;
}

// The facts the report does not fix, with their defaults (read from MachineConfig, so the table
// cannot disagree with the code) and the evidence for each choice.
Table configuration_table() {
  const isa::MachineConfig m;
  Table t;
  t.title = "Configuration (isa::MachineConfig defaults)";
  t.header = {"setting", "default", "evidence", "basis"};
  t.rows = {
      {"bank size", fmt::format("{} words", m.bank_words),
       "the 12-bit y field addresses one 4096-word window (UNIVAC 1219); every LATINT operand, up to "
       "D1000 at 4230, is a plain y from code at 2340",
       "listing + 1219 analogy"},
      {"memory size", fmt::format("{} words ({} banks)", m.memory_words, m.banks()),
       "the report numbers the memory banks 0..7; 8 banks of the 1219's 4096 words", "report + 1219 analogy"},
      {"NDRO (read-only) blocks", m.ndro.empty() ? "none" : fmt::format("{} blocks", m.ndro.size()),
       "the report names NDRO blocks of 128, 1024 and 2048 words but not where they are; writes to a "
       "configured block fault",
       "assumption"},
      {"memory cycle", fmt::format("{} µs", m.cycle_micros),
       "the 1219 timings (S1, S5) assume a 2 µs cycle; instruction times scale with the cycle",
       "1219 analogy"},
      {"instruction times", "the µs column",
       "UNIVAC 1219 values; the 1819A's own timings are unknown", "1219 analogy"},
      {"ADDA +1 quirk", m.adda_plus_one ? "on" : "off",
       "reported for the InfoAge 1219 only (S7); not assumed for the 1819A", "assumption"},
      {"bank of a data operand", "the bank of P (SR off)",
       "the 1219 takes data operands from the bank SR selects when SR enables it, else from the "
       "bank of P; the assembler checks a data operand against the bank an SRBANK'N declares (SR "
       "off, the bank of its instruction, until one does), checks that an ENTSR makes the "
       "declaration true, and every other operand against the bank of its instruction",
       "1219 analogy"},
  };
  return t;
}

std::string markdown_cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void print_markdown(std::ostream& out, const Table& t) {
  out << "### " << t.title << "\n\n|";
  for (const auto& h : t.header) out << ' ' << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) out << "---|";
  out << '\n';
  for (const Row& row : t.rows) {
    out << '|';
    for (const auto& cell : row) out << ' ' << markdown_cell(cell) << " |";
    out << '\n';
  }
  out << '\n';
}

// fmt pads by code points, so columns are measured the same way (µ and ⌊⌋ are several bytes).
std::size_t code_points(std::string_view s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

void print_text(std::ostream& out, const Table& t) {
  std::vector<std::size_t> width(t.header.size(), 0);
  const auto measure = [&](const Row& r) {
    for (std::size_t i = 0; i < r.size(); ++i)
      width[i] = std::max(width[i], code_points(r[i]));
  };
  measure(t.header);
  for (const Row& r : t.rows) measure(r);
  const auto line = [&](const Row& r) {
    std::string s;
    for (std::size_t i = 0; i < r.size(); ++i)
      s += i + 1 == r.size() ? r[i] : fmt::format("{:<{}}  ", r[i], width[i]);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    out << s << '\n';
  };
  out << t.title << '\n';
  line(t.header);
  for (const Row& r : t.rows) line(r);
  out << '\n';
}

void run_isa(bool markdown) {
  const Table tables[] = {instruction_table(false), instruction_table(true), configuration_table()};
  if (markdown)
    std::cout << "Basis: E = code and meaning in the report's listing (Fig. 2.2); A = UNIVAC 1219 by "
                 "analogy; U = 1219 semantics themselves uncertain.\n\n";
  for (const Table& t : tables) markdown ? print_markdown(std::cout, t) : print_text(std::cout, t);
}

}  // namespace

void add_isa_command(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("isa", "print the 1819A instruction table and machine configuration");
  cmd->add_flag("--markdown", *markdown, "as the Markdown tables of docs/isa.md");
  cmd->callback([markdown] { run_isa(*markdown); });
}

}  // namespace sharp::cli
