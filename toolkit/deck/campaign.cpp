#include "deck/campaign.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "montecarlo/spec.hpp"

namespace sharp::deck {

namespace {

// A TOML float that reads back to the same double (shortest round trip, with a point).
std::string number_text(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

class TableWriter {
 public:
  TableWriter(std::string& text, std::vector<std::pair<int, SourcePos>>& origins)
      : text_(text), origins_(origins), line_(static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1) {}
  void line(const std::string& s, const SourcePos& from) {
    text_ += s + '\n';
    origins_.emplace_back(line_++, from);
  }

 private:
  std::string& text_;
  std::vector<std::pair<int, SourcePos>>& origins_;
  int line_;
};

std::string list(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ", ") + number_text(x);
  return "[" + out + "]";
}

constexpr std::string_view kSpreads[] = {"normal", "uniform", "choice"};

void write_montecarlo(const MonteCarlo& m, TableWriter& w) {
  w.line("", m.pos);
  w.line("[montecarlo]", m.pos);
  w.line(fmt::format("runs = {}", m.runs), m.pos);
  if (m.points) w.line(fmt::format("{} = {}", m.points->along_x ? "points_x_ft" : "points_s", list(m.points->points)), m.points->pos);
  for (const Varied& v : m.dispersions) {
    w.line("", v.pos);
    w.line("[[montecarlo.dispersion]]", v.pos);
    w.line(fmt::format("target = \"{}\"", v.target), v.pos);
    w.line(fmt::format("distribution = \"{}\"", kSpreads[static_cast<std::size_t>(v.spread)]), v.pos);
    if (v.spread == Spread::normal) w.line(fmt::format("sigma = {}", number_text(v.sigma)), v.pos);
    if (v.min) w.line(fmt::format("min = {}", number_text(*v.min)), v.pos);
    if (v.max) w.line(fmt::format("max = {}", number_text(*v.max)), v.pos);
    if (v.spread == Spread::choice) {
      std::string values;
      for (const std::string& s : v.values) values += fmt::format("{}\"{}\"", values.empty() ? "" : ", ", s);
      w.line(fmt::format("values = [{}]", values), v.pos);
    }
  }
}

}  // namespace

ConvertedText converted_text(const Conversion& conversion) {
  ConvertedText out;
  out.text = fmt::format("# converted by `sharp convert` from the job deck {} (docs/decks.md)\n",
                         conversion.scenario.file.string()) +
             harness::write_scenario(conversion.scenario);
  if (conversion.montecarlo) {
    TableWriter w(out.text, out.origins);
    write_montecarlo(*conversion.montecarlo, w);
  }
  return out;
}

montecarlo::Campaign to_campaign(const Conversion& conversion, const harness::Program& program) {
  if (!conversion.montecarlo)
    throw Error(fmt::format("{} has no LOOP card: it is one flight (sharp run), not a Monte Carlo deck (docs/decks.md)",
                            conversion.scenario.file.string()));
  ConvertedText converted = converted_text(conversion);
  const std::filesystem::path table = conversion.scenario.file.string() + " (converted)";
  try {
    return montecarlo::make_campaign(std::move(converted.text), table, conversion.scenario, program);
  } catch (const SourceError& e) {
    // The converter checked the cards; what the campaign checks (points within the operate time,
    // bounds that keep a target physical) is reported at the card the table line comes from.
    for (const auto& [line, from] : converted.origins)
      if (line == e.pos().line && e.pos().file == table.string()) throw SourceError(from, e.message());
    throw;
  }
}

}  // namespace sharp::deck
