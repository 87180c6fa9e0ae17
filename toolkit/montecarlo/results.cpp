#include "montecarlo/results.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <boost/math/distributions/binomial.hpp>
#include <fmt/format.h>

#include "montecarlo/database.hpp"
#include "report/campaign.hpp"
#include "support/error.hpp"

namespace sharp::montecarlo {

namespace {

std::string_view point_unit(PointAxis axis) { return axis == PointAxis::time ? "s" : "ft"; }

std::string point_text(const Cell& c, PointAxis axis) {
  return c.point ? fmt::format("{:.{}f} {}", *c.point, axis == PointAxis::time ? 2 : 0, point_unit(axis)) : "per run";
}

}  // namespace

std::string statistics_table(const Statistics& s) {
  std::string out = fmt::format("{} runs. Errors are each configuration's values minus its nominal (undispersed) run;\n"
                                "A-B rows are configuration A minus configuration B on the same run.\n",
                                s.runs());
  std::string group;
  for (const Cell& c : s.cells()) {
    if (c.config != group) {
      group = c.config;
      out += fmt::format("\n{}{}\n{:<20} {:>9} {:>6} | {:>12} {:>12} | {:>12} {:>12} {:>12} {:>12}\n", group,
                         c.difference ? " (difference)" : "", "quantity", "point", "n", "STAT mean", "STAT sigma",
                         "exact mean", "exact sigma", "min", "max");
    }
    const Streaming e = c.exact();
    const std::string name = c.unit.empty() ? c.quantity : fmt::format("{} {}", c.quantity, c.unit);
    if (e.count() == 0) {
      out += fmt::format("{:<20} {:>9} {:>6} | (no samples)\n", name, point_text(c, s.axis()), 0);
      continue;
    }
    out += fmt::format("{:<20} {:>9} {:>6} | {:>12.5g} {:>12.5g} | {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g}\n", name,
                       point_text(c, s.axis()), e.count(), c.report.mean(), std::sqrt(c.report.variance()), e.mean(),
                       std::sqrt(e.variance()), e.min(), e.max());
  }
  return out;
}

std::string landing_summary(const Campaign& c, const Statistics& s) {
  if (!c.spec.zone) return "";
  const TouchdownZone& z = *c.spec.zone;
  std::string out = fmt::format("\nlanded: the touchdown at x {} to {} ft, below {} ft/s there{}\n", z.x_min_ft, z.x_max_ft,
                                z.sink_max_fps, z.first_contact ? " and at the first wheel's contact" : "");
  for (const Cell& cell : s.cells()) {
    if (cell.difference || cell.point || cell.quantity != kRunScalars[kLanded].name) continue;
    const Streaming e = cell.exact();
    const auto n = static_cast<double>(e.count());
    if (n == 0) continue;
    const double landed = std::round(e.mean() * n);
    using boost::math::binomial_distribution;
    const double low = binomial_distribution<>::find_lower_bound_on_p(n, landed, 0.025);
    const double high = binomial_distribution<>::find_upper_bound_on_p(n, landed, 0.025);
    out += fmt::format("  {:<12} {:.0f} of {:.0f} ({:.1f} %, 95 % interval {:.1f} to {:.1f} %)\n", cell.config, landed, n,
                       100 * landed / n, 100 * low, 100 * high);
  }
  return out;
}

std::string statistics_csv(const Statistics& s) {
  std::string out = "config,quantity,unit,point,point_unit,n,stat_mean,stat_variance,mean,variance,min,max\n";
  const std::string_view axis = point_unit(s.axis());
  for (const Cell& c : s.cells()) {
    const Streaming e = c.exact();
    // {} prints the shortest text that reads back to the same double.
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", c.config, c.quantity, c.unit,
                       c.point ? fmt::format("{}", *c.point) : std::string(), c.point ? axis : "", e.count(), c.report.mean(),
                       c.report.variance(), e.mean(), e.variance(), e.min(), e.max());
  }
  return out;
}

nlohmann::json statistics_json(const Campaign& c, const Statistics& s) {
  nlohmann::json doc;
  doc["scenario"] = c.scenario.name;
  doc["file"] = c.scenario.file.string();
  doc["seed"] = c.spec.seed;
  doc["runs"] = c.spec.runs;
  doc["folded"] = s.runs();
  doc["points"] = c.spec.points;
  doc["point_unit"] = point_unit(c.spec.axis);
  nlohmann::json dispersions = nlohmann::json::array();
  for (const Dispersion& d : c.spec.dispersions) dispersions.push_back(d.target);
  doc["dispersions"] = dispersions;
  doc["transitions"] = c.spec.transitions;
  if (const auto& z = c.spec.zone)
    doc["touchdown_zone"] = {{"x_min_ft", z->x_min_ft},
                             {"x_max_ft", z->x_max_ft},
                             {"sink_max_fps", z->sink_max_fps},
                             {"first_contact", z->first_contact}};
  nlohmann::json cells = nlohmann::json::array();
  for (const Cell& cell : s.cells()) {
    const Streaming e = cell.exact();
    nlohmann::json j{{"config", cell.config},      {"quantity", cell.quantity},
                     {"unit", cell.unit},          {"n", e.count()},
                     {"stat", {{"mean", cell.report.mean()}, {"variance", cell.report.variance()}}},
                     {"exact", {{"mean", e.mean()}, {"variance", e.variance()}, {"min", e.min()}, {"max", e.max()}}}};
    if (cell.point) j["point"] = *cell.point;
    cells.push_back(std::move(j));
  }
  doc["statistics"] = cells;
  return doc;
}

namespace {

report::Table html_statistics(const Statistics& s) {
  report::Table t({{"configuration"}, {"quantity"}, {"point", true}, {"n", true}, {"STAT mean", true},
                   {"STAT sigma", true}, {"exact mean", true}, {"exact sigma", true}, {"min", true}, {"max", true}});
  for (const Cell& c : s.cells()) {
    const Streaming e = c.exact();
    const std::string name = c.unit.empty() ? c.quantity : fmt::format("{} ({})", c.quantity, c.unit);
    if (e.count() == 0) {
      t.add({c.config, name, point_text(c, s.axis()), "0", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    const auto g = [](double v) { return fmt::format("{:.5g}", v); };
    t.add({c.config, name, point_text(c, s.axis()), fmt::format("{}", e.count()), g(c.report.mean()),
           g(std::sqrt(c.report.variance())), g(e.mean()), g(std::sqrt(e.variance())), g(e.min()), g(e.max())});
  }
  return t;
}

// Each variable's band per configuration: the nominal value plus the error's mean, and its sigma.
std::vector<report::BandChart> bands(const Campaign& c, const Statistics& s) {
  const Layout layout(c);
  std::vector<report::BandChart> out;
  for (std::size_t v = 0; v < layout.variables; ++v) {
    const Variable& var = kVariables[c.spec.variables[v]];
    report::BandChart chart{std::string(var.name), std::string(var.unit),
                            c.spec.axis == PointAxis::time ? "operate time (s)" : "x along the runway (ft)", c.spec.points, {}};
    for (std::size_t i = 0; i < layout.configs; ++i) {
      report::Band b{c.scenario.configs[i].name, {}, {}, {}};
      for (std::size_t p = 0; p < layout.points; ++p) {
        // The configurations' cells are laid out as their run values are (Statistics' constructor).
        const std::size_t at = layout.sample(i, v, p);
        const Streaming e = s.cells()[at].exact();
        const double nominal = s.nominal()[at];
        b.nominal.push_back(nominal);
        b.mean.push_back(e.count() ? nominal + e.mean() : std::nan(""));
        b.sigma.push_back(e.count() ? std::sqrt(e.variance()) : std::nan(""));
      }
      chart.bands.push_back(std::move(b));
    }
    out.push_back(std::move(chart));
  }
  return out;
}

}  // namespace

std::string statistics_html(const Campaign& c, const Statistics& s) {
  report::CampaignPage p;
  p.title = fmt::format("SHARP Monte Carlo campaign: {}", c.scenario.name);
  std::string dispersed, configs;
  for (const Dispersion& d : c.spec.dispersions) dispersed += (dispersed.empty() ? "" : ", ") + d.target;
  for (const harness::Configuration& k : c.scenario.configs) {
    configs += (configs.empty() ? "" : ", ") + k.name;
    p.configs.push_back(k.name);
  }
  p.facts = {{"Scenario", c.scenario.file.string()},
             {"Seed", fmt::format("{}", c.spec.seed)},
             {"Runs", fmt::format("{} folded of {}", s.runs(), c.spec.runs)},
             {"Configurations", configs},
             {"Points", c.spec.axis == PointAxis::time ? "operate times (s)" : "positions along x (ft)"},
             {"Dispersions", dispersed.empty() ? "none" : dispersed}};
  p.statistics = html_statistics(s);
  p.bands = bands(c, s);
  for (const TouchdownSample& t : s.touchdowns()) p.touchdowns.push_back({t.config, t.run, t.x_ft, t.y_ft});
  p.touchdown_note = fmt::format(
      "Where each configuration touched down (the main wheels' first contact, or the stop at the stop height "
      "before one): {} touchdowns of the first {} runs (the page keeps at most {} runs').",
      p.touchdowns.size(), std::min(s.runs(), Statistics::kTouchdownSample), Statistics::kTouchdownSample);
  return report::campaign_html(p);
}

Merged merge(const std::vector<std::filesystem::path>& shards, const harness::Program& program) {
  if (shards.empty()) throw Error("merge needs at least one campaign database");
  std::vector<std::unique_ptr<Database>> dbs;
  for (const auto& f : shards) dbs.push_back(std::make_unique<Database>(f));
  const Database& head = *dbs.front();
  for (const auto& db : dbs)
    if (db->scenario_text() != head.scenario_text() || db->seed() != head.seed() || db->runs() != head.runs())
      throw Error(fmt::format("{} and {} hold different campaigns", head.file().string(), db->file().string()));
  Merged m{campaign_of(head, program), Statistics(campaign_of(head, program), head.nominal())};
  for (std::uint64_t run = 0; run < head.runs(); ++run) {
    std::optional<RunRecord> r;
    for (const auto& db : dbs)
      if ((r = db->run(run))) break;
    if (!r) throw Error(fmt::format("no shard holds run {} of {}: finish that shard first (--resume)", run, head.runs()));
    m.statistics.add(*r);
  }
  return m;
}

}  // namespace sharp::montecarlo
