// `sharp run DECK|SCENARIO [--out DIR]`: the report's DRIVER (docs/decks.md). A legacy job deck is
// converted to a scenario and flown by the same runner as a scenario file; `sharp convert DECK`
// writes that scenario as TOML.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "avionics-fixed/program.hpp"
#include "cli/commands.hpp"
#include "deck/campaign.hpp"
#include "deck/convert.hpp"
#include "deck/deck.hpp"
#include "deck/driver.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

namespace sharp::cli {
namespace {

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

deck::Conversion convert(const std::string& file, const std::string& text) {
  deck::Conversion c = deck::to_scenario(deck::parse_deck(text, file), stoland::program());
  for (const std::string& n : c.notes) std::cerr << "sharp: note: " << n << '\n';
  return c;
}

harness::Scenario load(const std::string& file) {
  const std::string text = read_text(file);
  if (deck::looks_like_deck(text)) return convert(file, text).scenario;
  return harness::parse_scenario(text, file);
}

struct RunOptions {
  std::string file;
  std::string out;
};

struct ConvertOptions {
  std::string deck;
  std::string output;
};

void run_convert(const ConvertOptions& o) {
  const std::string text = read_text(o.deck);
  if (!deck::looks_like_deck(text)) throw Error(o.deck + " is not a job deck (its first card is no deck command)");
  const std::string toml = deck::converted_text(convert(o.deck, text)).text;
  if (o.output.empty()) {
    std::cout << toml;
    return;
  }
  std::ofstream out(o.output, std::ios::binary);
  if (!(out << toml)) throw Error("cannot write " + o.output);
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto run = std::make_shared<RunOptions>();
  auto* r = app.add_subcommand("run", "run a job deck or a scenario with the DRIVER's print-outs (docs/decks.md)");
  r->add_option("file", run->file, "job deck (Tables 4.1-4.6) or scenario (TOML)")->required();
  r->add_option("--out", run->out, "folder for the files the run writes (the IDYNTP time history); default: .");
  r->callback([run] {
    const harness::Scenario s = load(run->file);
    deck::drive(stoland::program(), s, std::cout, run->out);
  });
  auto conv = std::make_shared<ConvertOptions>();
  auto* c = app.add_subcommand("convert", "write a job deck as the equivalent scenario (TOML)");
  c->add_option("deck", conv->deck, "job deck")->required();
  c->add_option("-o,--output", conv->output, "scenario file to write (default: standard output)");
  c->callback([conv] { run_convert(*conv); });
}

}  // namespace sharp::cli
