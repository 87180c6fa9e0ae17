#include "harness/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "support/error.hpp"

namespace sharp::harness {

namespace {

// Reads one TOML document, checking every key against what the format knows.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::source_region& at, const std::string& message) const {
    throw SourceError({file_, static_cast<int>(at.begin.line), static_cast<int>(at.begin.column)}, message);
  }
  [[noreturn]] void fail(const toml::node& at, const std::string& message) const { fail(at.source(), message); }

  // Every key of `table` must be one of `known`.
  void keys(const toml::table& table, std::initializer_list<std::string_view> known, std::string_view where) const {
    for (const auto& [key, node] : table) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      (void)node;
      fail(key.source(), fmt::format("unknown key '{}' in {} (known: {})", key.str(), where, list));
    }
  }

  const toml::table* table(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(*n, fmt::format("'{}' must be a table", key));
    return n->as_table();
  }

  double number(const toml::node& n, std::string_view key) const {
    if (const auto v = n.value<double>()) {
      if (!std::isfinite(*v)) fail(n, fmt::format("'{}' must be a finite number", key));
      return *v;
    }
    fail(n, fmt::format("'{}' must be a number", key));
  }
  void number(const toml::table& t, std::string_view key, double& out) const {
    if (const toml::node* n = t.get(key)) out = number(*n, key);
  }
  void integer(const toml::table& t, std::string_view key, std::int64_t low, std::int64_t& out) const {
    const toml::node* n = t.get(key);
    if (!n) return;
    const auto v = n->value_exact<std::int64_t>();
    if (!v) fail(*n, fmt::format("'{}' must be an integer", key));
    if (*v < low) fail(*n, fmt::format("'{}' must be at least {}", key, low));
    out = *v;
  }
  std::optional<std::string> string(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(*n, fmt::format("'{}' must be a string", key));
    return std::string(*n->value<std::string_view>());
  }
  void boolean(const toml::table& t, std::string_view key, std::optional<bool>& out) const {
    const toml::node* n = t.get(key);
    if (!n) return;
    if (!n->is_boolean()) fail(*n, fmt::format("'{}' must be true or false", key));
    out = *n->value<bool>();
  }

  SourcePos pos(const toml::node& n) const {
    return {file_, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
  }
  std::vector<CellValue> cells(const toml::table& t) const {
    std::vector<CellValue> out;
    for (const auto& [key, node] : t) out.push_back({std::string(key.str()), number(node, key.str()), pos(node)});
    return out;
  }

  Form form(const toml::node& n) const {
    if (!n.is_string()) fail(n, "a form is a string: float, fixed or 1819");
    try {
      return parse_form(*n.value<std::string_view>());
    } catch (const Error& e) {
      fail(n, e.what());
    }
  }

 private:
  std::string file_;
};

void read_trim(const Reader& r, const toml::table& t, aircraft::TrimRequest& trim) {
  r.keys(t, {"veq_kt", "height_ft", "gamma_deg", "flaps_deg", "psi_deg", "x_ft", "y_ft", "gear_down"}, "[trim]");
  r.number(t, "veq_kt", trim.veq_kt);
  r.number(t, "height_ft", trim.height_ft);
  r.number(t, "gamma_deg", trim.gamma_deg);
  r.number(t, "flaps_deg", trim.flaps_deg);
  r.number(t, "psi_deg", trim.psi_deg);
  r.number(t, "x_ft", trim.x_ft);
  r.number(t, "y_ft", trim.y_ft);
  r.boolean(t, "gear_down", trim.gear_down);
}

void read_environment(const Reader& r, const toml::table& t, EnvironmentChoice& e) {
  using aircraft::environment::TurbulenceSeverity;
  r.keys(t, {"turbulence", "wind_kt"}, "[environment]");
  if (const auto s = r.string(t, "turbulence")) {
    if (*s == "none") e.turbulence.reset();
    else if (*s == "light") e.turbulence = TurbulenceSeverity::light;
    else if (*s == "moderate") e.turbulence = TurbulenceSeverity::moderate;
    else if (*s == "severe") e.turbulence = TurbulenceSeverity::severe;
    else r.fail(*t.get("turbulence"), "turbulence is none, light, moderate or severe");
  }
  r.number(t, "wind_kt", e.wind_kt);
  if (e.wind_kt < 0) r.fail(*t.get("wind_kt"), "wind_kt is a speed, 0 or more");
}

void read_interface(const Reader& r, const toml::table& t, InterfaceConfig& c) {
  r.keys(t, {"delay_in_frames", "delay_out_frames", "flaps"}, "[interface]");
  if (const auto f = r.string(t, "flaps")) {
    if (*f == "held") c.flaps = FlapCommand::held;
    else if (*f == "avionics") c.flaps = FlapCommand::avionics;
    else r.fail(*t.get("flaps"), "flaps is held (the trim's setting, as the report's runs) or avionics (IDLFCS)");
  }
  std::int64_t in = c.delay_in_frames, out = c.delay_out_frames;
  r.integer(t, "delay_in_frames", 0, in);
  r.integer(t, "delay_out_frames", 0, out);
  c.delay_in_frames = static_cast<int>(in);
  c.delay_out_frames = static_cast<int>(out);
}

// time_s, or cycle: the operate frame N (1 the first), applied at (N - 1) frames.
void read_when(const Reader& r, const toml::node& item, const toml::table& t, Event& e) {
  const toml::node* time = t.get("time_s");
  const toml::node* cycle = t.get("cycle");
  if (time && cycle) r.fail(*cycle, "an event has time_s or cycle, not both");
  if (time) {
    e.time_s = r.number(*time, "time_s");
    if (e.time_s < 0) r.fail(*time, "time_s is 0 or more");
    return;
  }
  if (!cycle) r.fail(item, "an event needs time_s or cycle");
  std::int64_t n = 1;
  r.integer(t, "cycle", 1, n);
  if (n > std::numeric_limits<int>::max()) r.fail(*cycle, "cycle is too large");
  e.cycle = static_cast<int>(n);
  e.time_s = static_cast<double>(n - 1) * aircraft::kCycleSeconds;
}

// Mode n's button is ID(n + 1) (Appendix B-3): modes 0..15.
void read_presses(const Reader& r, const toml::node& node, std::vector<CellValue>& set) {
  const toml::array* modes = node.as_array();
  if (!modes || modes->empty()) r.fail(node, "press is a list of mode numbers: press = [6, 9]");
  for (const toml::node& m : *modes) {
    const auto n = m.value_exact<std::int64_t>();
    if (!n || *n < 0 || *n > 15) r.fail(m, "a mode number is an integer 0..15 (mode n is the button ID(n+1))");
    set.push_back({fmt::format("ID({})", *n + 1), -1.0, r.pos(m)});
  }
}

std::vector<Event> read_events(const Reader& r, const toml::node& node) {
  const toml::array* list = node.as_array();
  if (!list) r.fail(node, "'event' is an array of tables: [[event]]");
  std::vector<Event> events;
  for (const toml::node& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) r.fail(item, "each [[event]] is a table");
    r.keys(*t, {"time_s", "cycle", "set", "press"}, "[[event]]");
    Event e;
    read_when(r, item, *t, e);
    if (const toml::table* set = r.table(*t, "set")) e.set = r.cells(*set);
    if (const toml::node* press = t->get("press")) read_presses(r, *press, e.set);
    if (e.set.empty()) r.fail(item, "an event needs set = { CELL = value, ... } or press = [mode, ...]");
    events.push_back(std::move(e));
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  return events;
}

std::vector<Configuration> read_configs(const Reader& r, const toml::table& t) {
  std::vector<Configuration> configs;
  for (const auto& [key, node] : t) {
    Configuration c;
    c.name = std::string(key.str());
    if (node.is_string()) {
      c.default_form = r.form(node);
    } else if (const toml::table* forms = node.as_table()) {
      for (const auto& [routine, form] : *forms) {
        if (routine.str() == "default") c.default_form = r.form(form);
        else c.forms[std::string(routine.str())] = r.form(form);
      }
    } else {
      r.fail(node, "a configuration is a form (\"fixed\") or a table { default = \"fixed\", ROUTINE = \"1819\" }");
    }
    configs.push_back(std::move(c));
  }
  return configs;
}

void read_tolerances(const Reader& r, const toml::table& t, Tolerances& tol) {
  r.keys(t, {"lsb", "cells", "trajectory"}, "[tolerance]");
  r.number(t, "lsb", tol.lsb);
  const auto map = [&](std::string_view key, std::map<std::string, double, std::less<>>& out) {
    if (const toml::table* m = r.table(t, key))
      for (const auto& [name, node] : *m) {
        const double v = r.number(node, name.str());
        if (v < 0) r.fail(node, "a tolerance is 0 or more");
        out[std::string(name.str())] = v;
      }
  };
  map("cells", tol.cells);
  map("trajectory", tol.trajectory);
}

Scenario read(const toml::table& doc, const Reader& r, const std::filesystem::path& file) {
  r.keys(doc,
         {"name", "description", "duration_s", "ic_frames", "seed", "mode", "flying", "tracing", "trim",
          "environment", "interface", "stl", "event", "configs", "tolerance"},
         "the scenario");
  Scenario s;
  s.file = file;
  s.name = r.string(doc, "name").value_or(file.stem().string());
  s.description = r.string(doc, "description").value_or("");
  r.number(doc, "duration_s", s.duration_s);
  if (!(s.duration_s > 0)) r.fail(*doc.get("duration_s"), "duration_s must be positive");
  std::int64_t ic = s.ic_frames, seed = static_cast<std::int64_t>(s.seed);
  r.integer(doc, "ic_frames", 0, ic);
  r.integer(doc, "seed", 0, seed);
  s.ic_frames = static_cast<int>(ic);
  s.seed = static_cast<std::uint64_t>(seed);
  if (const auto m = r.string(doc, "mode")) {
    if (*m == "independent") s.mode = CompareMode::independent;
    else if (*m == "lockstep") s.mode = CompareMode::lockstep;
    else if (*m == "both") s.mode = CompareMode::both;
    else r.fail(*doc.get("mode"), "mode is independent, lockstep or both");
  }
  s.flying = r.string(doc, "flying").value_or("");
  if (const auto tr = r.string(doc, "tracing")) {
    if (*tr == "record") s.tracing = Tracing::record;
    else if (*tr == "off") s.tracing = Tracing::off;
    else r.fail(*doc.get("tracing"), "tracing is record or off");
  }
  const toml::table* trim = r.table(doc, "trim");
  if (!trim) throw SourceError({file.string(), 1, 1}, "a scenario needs a [trim] table (the initial condition)");
  read_trim(r, *trim, s.trim);
  if (const toml::table* e = r.table(doc, "environment")) read_environment(r, *e, s.environment);
  if (const toml::table* i = r.table(doc, "interface")) read_interface(r, *i, s.interface);
  if (const toml::table* c = r.table(doc, "stl")) s.cells = r.cells(*c);
  if (const toml::node* e = doc.get("event")) s.events = read_events(r, *e);
  if (const toml::table* c = r.table(doc, "configs")) s.configs = read_configs(r, *c);
  if (s.configs.empty())
    for (Form f : kForms) s.configs.push_back(Configuration::uniform(f));
  if (const toml::table* t = r.table(doc, "tolerance")) read_tolerances(r, *t, s.tolerances);
  if (!s.flying.empty() &&
      std::none_of(s.configs.begin(), s.configs.end(), [&](const Configuration& c) { return c.name == s.flying; }))
    r.fail(*doc.get("flying"), fmt::format("flying names no configuration of [configs]: {}", s.flying));
  return s;
}

}  // namespace

std::string_view mode_name(CompareMode mode) {
  switch (mode) {
    case CompareMode::independent: return "independent";
    case CompareMode::lockstep: return "lockstep";
    case CompareMode::both: return "both";
  }
  return "?";
}

Scenario parse_scenario(std::string_view text, const std::filesystem::path& name) {
  const Reader reader(name.string());
  try {
    const toml::table doc = toml::parse(text, name.string());
    return read(doc, reader, name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw SourceError({name.string(), static_cast<int>(b.line), static_cast<int>(b.column)},
                      std::string(e.description()));
  }
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read the scenario " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file);
}

}  // namespace sharp::harness
