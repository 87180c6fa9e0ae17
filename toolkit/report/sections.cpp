#include "report/sections.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include <fmt/format.h>

#include "report/numbers.hpp"

namespace sharp::report {
namespace {

// A configuration's overflows in its own flight go by its name; those of the lockstep set are marked.
std::string run_label(const Overflow& o) { return o.run == "lockstep" ? o.config + " (lockstep)" : o.config; }

std::string text_or_dash(const std::optional<std::string>& s) { return s ? *s : "-"; }
std::string count(std::int64_t n) { return std::to_string(n); }
std::string lsb(double x) { return fixed(x, 2); }
std::string microseconds(double x) { return fixed(x, 1); }

template <class T>
void add_distinct(std::vector<T>& list, const T& item) {
  if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
}

// "all float (14 routines)", or the routines of each form: "1819: LATINT; fixed: INTEGC, INTEGG".
std::string forms_summary(const Config& c) {
  if (c.forms.empty()) return "no routines";
  std::vector<std::pair<std::string, std::vector<std::string>>> by_form;
  for (const auto& f : c.forms) {
    auto it = std::find_if(by_form.begin(), by_form.end(), [&](const auto& g) { return g.first == f.form; });
    if (it == by_form.end()) it = by_form.insert(by_form.end(), {f.form, {}});
    it->second.push_back(f.routine);
  }
  if (by_form.size() == 1)
    return fmt::format("all {} ({} routine{})", by_form[0].first, c.forms.size(),
                       c.forms.size() == 1 ? "" : "s");
  std::vector<std::string> parts;
  for (const auto& [form, routines] : by_form)
    parts.push_back(fmt::format("{}: {}", form, fmt::join(routines, ", ")));
  return fmt::format("{}", fmt::join(parts, "; "));
}

std::string cell_status(const CellDivergence& c, Table& table) {
  std::string status = c.pass ? (c.exception ? "exception" : "pass") : "FAIL";
  // Appended piecewise: GCC 12 at -O3 reports a false -Wrestrict for " " + std::string.
  if (c.exception) status.append(" ").append(table.note(*c.exception));
  return status;
}

// How far past its tolerance a trajectory difference went (1 = at the tolerance).
double tolerance_fraction(const TrajectoryDivergence& t) {
  if (t.tolerance > 0) return t.max_abs / t.tolerance;
  return t.max_abs > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

Clock::Clock(double frame_s) {
  // The fewest decimals (at most 6) that write the frame period exactly enough to tell frames apart.
  while (decimals_ < 6) {
    const double scaled = frame_s * std::pow(10.0, decimals_);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals_;
  }
}
std::string Clock::operator()(double t_s) const { return fixed(t_s, decimals_); }
std::string Clock::operator()(const std::optional<double>& t_s) const { return t_s ? (*this)(*t_s) : "-"; }

std::string pair_name(const std::string& a, const std::string& b) { return a + " vs " + b; }

std::vector<std::pair<std::string, std::string>> scenario_facts(const Document& d) {
  const auto& s = d.scenario;
  std::vector<std::pair<std::string, std::string>> facts{{"scenario", s.name}};
  if (s.file) facts.emplace_back("file", *s.file);
  if (s.description) facts.emplace_back("description", *s.description);
  const std::string flyer = s.flying.value_or("one configuration");
  facts.emplace_back("mode", s.mode == "independent"
                                 ? "independent: each configuration flies its own aircraft"
                             : s.mode == "lockstep"
                                 ? fmt::format("lockstep: {} flies, the others get its inputs every frame", flyer)
                                 : fmt::format("both: cells compared in lockstep ({} flies, the others get its inputs "
                                               "every frame), trajectories in independent flights",
                                               flyer));
  facts.emplace_back("run", fmt::format("{} frames of {} s = {} s, seed {}", s.frames, exact(s.frame_s),
                                        exact(s.duration_s), s.seed));
  facts.emplace_back("tool", d.tool + " " + d.version);
  return facts;
}

// The wheel that met the runway first: the nose wheel's contact in full, since it may come far
// ahead of the mains' touchdown; just "main wheels" when they were first.
std::string first_contact_text(const std::optional<Touchdown>& t) {
  if (!t || !t->first_contact) return "-";
  const FirstContact& c = *t->first_contact;
  if (c.gear == "main") return "main wheels";
  return fmt::format("nose wheel first at {:.2f} s, x {:.1f} ft, sink {:.2f} ft/s", c.time_s, c.x_ft, c.sink_rate_fps);
}

Table configs_table(const Document& d) {
  Table t({{"configuration"}, {"forms"}, {"frames", true}, {"stopped"}, {"touchdown"}, {"theta (deg)", true},
           {"first contact"}});
  for (const auto& c : d.configs) {
    const std::string touchdown =
        c.touchdown ? fmt::format("{:.2f} s, x {:.1f} ft, y {:.1f} ft, sink {:.2f} ft/s", c.touchdown->time_s,
                                  c.touchdown->x_ft, c.touchdown->y_ft, c.touchdown->sink_rate_fps)
                    : "-";
    const std::string theta = c.touchdown && c.touchdown->theta_deg ? fixed(*c.touchdown->theta_deg, 2) : "-";
    t.add({c.name, forms_summary(c), c.frames ? count(*c.frames) : "-", text_or_dash(c.stop), touchdown, theta,
           first_contact_text(c.touchdown)},
          c.stop.has_value());
  }
  return t;
}

Table pair_summary_table(const Document& d) {
  struct Pair {
    std::string a, b;
    std::size_t cells = 0, beyond = 0, exceptions = 0;
    const CellDivergence* worst = nullptr;
  };
  std::vector<Pair> pairs;
  for (const auto& c : d.divergence) {
    auto it =
        std::find_if(pairs.begin(), pairs.end(), [&](const Pair& p) { return p.a == c.a && p.b == c.b; });
    if (it == pairs.end()) it = pairs.insert(pairs.end(), Pair{c.a, c.b});
    ++it->cells;
    it->beyond += c.pass ? 0 : 1;
    it->exceptions += c.exception ? 1 : 0;
    if (!it->worst || c.max_lsb > it->worst->max_lsb) it->worst = &c;
  }
  Table t({{"pair"},
           {"cells", true},
           {"failing", true},
           {"exceptions", true},
           {"worst cell"},
           {"max LSB", true},
           {"tol LSB", true}});
  for (const auto& p : pairs)
    t.add({pair_name(p.a, p.b), count(std::int64_t(p.cells)), count(std::int64_t(p.beyond)),
           count(std::int64_t(p.exceptions)), p.worst->name, lsb(p.worst->max_lsb),
           lsb(p.worst->tolerance_lsb)},
          p.beyond > 0);
  return t;
}

std::vector<const CellDivergence*> worst_cells_first(const Document& d) {
  std::vector<const CellDivergence*> rows;
  for (const auto& c : d.divergence) rows.push_back(&c);
  std::stable_sort(rows.begin(), rows.end(), [](const CellDivergence* x, const CellDivergence* y) {
    if (x->pass != y->pass) return !x->pass;
    return x->max_lsb > y->max_lsb;
  });
  return rows;
}

std::size_t failing_cells(const Document& d) {
  return std::size_t(
      std::count_if(d.divergence.begin(), d.divergence.end(), [](const auto& c) { return !c.pass; }));
}

Table cell_divergence_table(const Document& d, const std::vector<const CellDivergence*>& rows) {
  const Clock clock(d.scenario.frame_s);
  Table t({{"pair"},
           {"cell"},
           {"no.", true},
           {"unit"},
           {"max", true},
           {"max LSB", true},
           {"RMS", true},
           {"RMS LSB", true},
           {"t max (s)", true},
           {"first > tol (s)", true},
           {"tol LSB", true},
           {"status"}});
  for (const auto* c : rows)
    t.add({pair_name(c->a, c->b), c->name, c->cell ? count(*c->cell) : "-", c->unit, significant(c->max_abs),
           lsb(c->max_lsb), significant(c->rms), lsb(c->rms_lsb), clock(c->time_of_max_s),
           clock(c->first_beyond_s), lsb(c->tolerance_lsb), cell_status(*c, t)},
          !c->pass);
  return t;
}

Table trajectory_divergence_table(const Document& d) {
  std::vector<const TrajectoryDivergence*> rows;
  for (const auto& v : d.trajectory_divergence) rows.push_back(&v);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const TrajectoryDivergence* x, const TrajectoryDivergence* y) {
                     if (x->pass != y->pass) return !x->pass;
                     return tolerance_fraction(*x) > tolerance_fraction(*y);
                   });
  const Clock clock(d.scenario.frame_s);
  Table t({{"pair"},
           {"variable"},
           {"unit"},
           {"max", true},
           {"RMS", true},
           {"t max (s)", true},
           {"first > tol (s)", true},
           {"tolerance", true},
           {"of tol", true},
           {"status"}});
  for (const auto* v : rows)
    t.add({pair_name(v->a, v->b), v->name, v->unit, significant(v->max_abs), significant(v->rms),
           clock(v->time_of_max_s), clock(v->first_beyond_s), significant(v->tolerance),
           percent(v->max_abs, v->tolerance), v->pass ? "pass" : "FAIL"},
          !v->pass);
  return t;
}

Table navigation_error_table(const Document& d, const NavigationError& n) {
  const Clock clock(d.scenario.frame_s);
  const auto figure = [](const std::optional<double>& x) { return x ? significant(*x) : std::string("-"); };
  Table t({{"config"}, {"axis"}, {"estimate"}, {"truth"}, {"unit"}, {"mean", true}, {"sigma", true},
           {"max |error|", true}, {"t max (s)", true}});
  for (const auto& c : n.configs)
    for (const auto& a : c.axes)
      t.add({c.config, a.name, a.cell, a.truth, a.unit, figure(a.mean), figure(a.sigma), figure(a.max_abs),
             clock(a.time_of_max_s)});
  return t;
}

std::optional<Table> navaid_switch_table(const Document& d, const NavigationError& n) {
  const Clock clock(d.scenario.frame_s);
  Table t({{"config"}, {"t (s)", true}, {"INAVSL"}, {"window (s)", true}, {"step (ft)", true}, {"moved (ft)", true},
           {"largest step a frame (ft)", true}, {"within 10 ft after (s)", true}});
  bool any = false;
  for (const auto& c : n.configs)
    for (const auto& s : c.switches) {
      any = true;
      t.add({c.config, clock(s.time_s), fmt::format("{:g} -> {:g}", s.from, s.to), clock(s.window_s),
             significant(s.step_ft), significant(s.moved_ft), significant(s.largest_step_ft),
             clock(s.settled_after_s)});
    }
  if (!any) return std::nullopt;
  return t;
}

std::vector<OverflowGroup> overflow_groups(const Document& d) {
  using Key = std::tuple<std::string, std::string, std::optional<std::string>, std::optional<std::string>>;
  std::vector<std::pair<Key, OverflowGroup>> groups;
  for (const auto& o : d.overflows) {
    const Key key{run_label(o), o.source, o.routine, o.cell};
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
    if (it == groups.end()) {
      it = groups.insert(groups.end(), {key, OverflowGroup{}});
      it->second.first = &o;
    }
    auto& g = it->second;
    if (o.first_time_s < g.first->first_time_s) g.first = &o;
    g.count += o.count;
    add_distinct(g.operations, o.operation);
    if (o.explained) add_distinct(g.explanations, *o.explained);
    g.explained = g.explained && o.explained.has_value();
  }
  std::vector<OverflowGroup> out;
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  std::stable_sort(out.begin(), out.end(), [](const OverflowGroup& x, const OverflowGroup& y) {
    if (x.explained != y.explained) return !x.explained;
    return x.count > y.count;
  });
  return out;
}

std::int64_t unexplained_overflows(const Document& d) {
  std::int64_t n = 0;
  for (const auto& o : d.overflows) n += o.explained ? 0 : o.count;
  return n;
}

Table overflow_group_table(const Document& d, const std::vector<OverflowGroup>& groups) {
  const Clock clock(d.scenario.frame_s);
  Table t({{"config"},
           {"source"},
           {"routine"},
           {"cell"},
           {"count", true},
           {"first (s)", true},
           {"operation"},
           {"where"},
           {"status"}});
  for (const auto& g : groups) {
    std::string status = g.explained ? "explained" : "UNEXPLAINED";
    for (const auto& e : g.explanations) status.append(" ").append(t.note(e));
    const auto& o = *g.first;
    t.add({run_label(o), o.source, text_or_dash(o.routine), text_or_dash(o.cell), count(g.count),
           clock(o.first_time_s), fmt::format("{}", fmt::join(g.operations, ", ")), text_or_dash(o.where),
           status},
          !g.explained);
  }
  return t;
}

Table overflow_site_table(const Document& d) {
  const Clock clock(d.scenario.frame_s);
  Table t({{"config"},
           {"source"},
           {"routine"},
           {"cell"},
           {"where"},
           {"first (s)", true},
           {"count", true},
           {"operation"},
           {"description"},
           {"explained"}});
  for (const auto& o : d.overflows)
    t.add({run_label(o), o.source, text_or_dash(o.routine), text_or_dash(o.cell), text_or_dash(o.where),
           clock(o.first_time_s), count(o.count), o.operation, o.description,
           o.explained ? *o.explained : "NO"},
          !o.explained);
  return t;
}

Table core_bank_table(const Core& core) {
  Table t({{"bank", true},
           {"code", true},
           {"constant", true},
           {"data", true},
           {"common", true},
           {"used", true},
           {"capacity", true},
           {"used %", true}});
  const auto add = [&](std::string label, const CoreBank& b, std::int64_t capacity) {
    t.add({std::move(label), count(b.code), count(b.constant), count(b.data), count(b.common), count(b.used),
           count(capacity), percent(double(b.used), double(capacity))},
          b.used > capacity);
  };
  CoreBank total;
  for (const auto& b : core.banks) {
    add(count(b.bank), b, core.bank_words);
    total.code += b.code;
    total.constant += b.constant;
    total.data += b.data;
    total.common += b.common;
    total.used += b.used;
  }
  if (core.banks.size() > 1) add("all", total, core.bank_words * std::int64_t(core.banks.size()));
  return t;
}

Table core_routine_table(const Core& core) {
  Table t({{"routine"},
           {"bank", true},
           {"entry", true},
           {"code", true},
           {"constant", true},
           {"data", true},
           {"words", true},
           {"of bank", true}});
  for (const auto& r : core.routines)
    t.add({r.name, count(r.bank), r.entry, count(r.code), count(r.constant), count(r.data), count(r.words),
           percent(double(r.words), double(core.bank_words))});
  return t;
}

std::string timing_basis(const ConfigCycles& c) {
  return c.measured ? "measured (1819A emulator)" : "estimated (NEWFI cost model)";
}

std::string frame_budget(const Cycles& cycles) {
  return fmt::format("{} us ({} ms)", significant(cycles.frame_budget_us, 6),
                     significant(cycles.frame_budget_us / 1000, 6));
}

Table frame_cycles_table(const Document& d) {
  const auto& cycles = d.cycles;
  const Clock clock(d.scenario.frame_s);
  Table t({{"config"},
           {"basis"},
           {"min (us)", true},
           {"mean (us)", true},
           {"max (us)", true},
           {"mean %", true},
           {"max %", true},
           {"worst frame", true},
           {"at (s)", true}});
  for (const auto& c : cycles.configs) {
    const auto& f = c.frame;
    t.add({c.config, timing_basis(c), microseconds(f.min_us), microseconds(f.mean_us), microseconds(f.max_us),
           percent(f.mean_us, cycles.frame_budget_us), percent(f.max_us, cycles.frame_budget_us),
           count(f.worst_frame), clock(f.worst_time_s)},
          f.max_us > cycles.frame_budget_us);
  }
  return t;
}

Table routine_cycles_table(const Cycles& cycles, const ConfigCycles& config) {
  Table t({{"routine"},
           {"calls", true},
           {"min (us)", true},
           {"mean (us)", true},
           {"max (us)", true},
           {"max % of frame", true}});
  for (const auto& r : config.routines)
    t.add({r.name, count(r.calls), microseconds(r.min_us), microseconds(r.mean_us), microseconds(r.max_us),
           percent(r.max_us, cycles.frame_budget_us)});
  return t;
}

}  // namespace sharp::report
