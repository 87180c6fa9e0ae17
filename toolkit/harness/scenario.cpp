#include "harness/scenario.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "harness/navaid_errors_toml.hpp"
#include "harness/waypoints.hpp"
#include "support/error.hpp"
#include "support/toml_reader.hpp"

namespace sharp::harness {

namespace {

// Reads one TOML document, checking every key against what the format knows.
class Reader : public TomlReader {
 public:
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
  // A seed is any unsigned 64-bit value. TOML's integers stop at 2^63 - 1, so a larger one (half of a
  // Monte Carlo campaign's run seeds) is written as a string of its digits.
  std::uint64_t seed(const toml::node& n) const {
    constexpr std::string_view kRange = "'seed' must be an integer from 0 to 18446744073709551615 (a string of its digits above 2^63 - 1)";
    if (const auto v = n.value_exact<std::int64_t>()) {
      if (*v < 0) fail(n, std::string(kRange));
      return static_cast<std::uint64_t>(*v);
    }
    const auto text = n.value_exact<std::string>();
    std::uint64_t value = 0;
    if (!text || text->empty() || text->front() == '+' ||
        std::from_chars(text->data(), text->data() + text->size(), value) != std::from_chars_result{text->data() + text->size(), std::errc{}})
      fail(n, std::string(kRange));
    return value;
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
};

void read_trim(const Reader& r, const toml::table& t, aircraft::TrimRequest& trim, bool& in_wind) {
  r.keys(t,
         {"veq_kt", "height_ft", "gamma_deg", "gamma_h_deg", "flaps_deg", "psi_deg", "x_ft", "y_ft", "gear_down",
          "max_iterations",
          "deltrim_min_rad", "deltrim_max_rad", "pclp_min_deg", "pclp_max_deg", "theta_min_deg", "theta_max_deg",
          "in_wind"},
         "[trim]");
  std::optional<bool> wind = in_wind;
  r.boolean(t, "in_wind", wind);
  in_wind = *wind;
  std::int64_t iterations = trim.max_iterations;
  r.integer(t, "max_iterations", 1, iterations);
  if (iterations > 100000) r.fail(*t.get("max_iterations"), "max_iterations is at most 100000");
  trim.max_iterations = static_cast<int>(iterations);
  aircraft::TrimLimits& l = trim.limits;
  r.number(t, "deltrim_min_rad", l.deltrim_min_rad);
  r.number(t, "deltrim_max_rad", l.deltrim_max_rad);
  r.number(t, "pclp_min_deg", l.pclp_min_deg);
  r.number(t, "pclp_max_deg", l.pclp_max_deg);
  r.number(t, "theta_min_deg", l.theta_min_deg);
  r.number(t, "theta_max_deg", l.theta_max_deg);
  r.number(t, "veq_kt", trim.veq_kt);
  r.number(t, "height_ft", trim.height_ft);
  r.number(t, "gamma_deg", trim.gamma_deg);
  r.number(t, "flaps_deg", trim.flaps_deg);
  r.number(t, "psi_deg", trim.psi_deg);
  r.number(t, "gamma_h_deg", trim.gamma_h_deg);
  r.number(t, "x_ft", trim.x_ft);
  r.number(t, "y_ft", trim.y_ft);
  r.boolean(t, "gear_down", trim.gear_down);
}

// [start, end] in seconds of operate, 0 <= start < end.
std::array<double, 2> read_window(const Reader& r, const toml::node& n, std::string_view key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) r.fail(n, fmt::format("'{}' is [start, end], in seconds of operate", key));
  const double start = r.number(*a->get(0), key), end = r.number(*a->get(1), key);
  if (start < 0 || end <= start) r.fail(n, fmt::format("'{}' is [start, end] with 0 <= start < end", key));
  return {start, end};
}

void read_environment(const Reader& r, const toml::table& t, EnvironmentChoice& e) {
  using aircraft::environment::TurbulenceSeverity;
  r.keys(t, {"turbulence", "wind_kt", "wind_from_deg", "runway_elevation_ft", "navaid_outage_s", "mls", "tacan", "vor",
             "sensors", "ils"},
         "[environment]");
  if (const auto s = r.string(t, "turbulence")) {
    if (*s == "none") e.turbulence.reset();
    else if (*s == "light") e.turbulence = TurbulenceSeverity::light;
    else if (*s == "moderate") e.turbulence = TurbulenceSeverity::moderate;
    else if (*s == "severe") e.turbulence = TurbulenceSeverity::severe;
    else r.fail(*t.get("turbulence"), "turbulence is none, light, moderate or severe");
  }
  r.number(t, "wind_kt", e.wind_kt);
  if (e.wind_kt < 0) r.fail(*t.get("wind_kt"), "wind_kt is a speed, 0 or more");
  r.number(t, "wind_from_deg", e.wind_from_deg);
  r.number(t, "runway_elevation_ft", e.runway_elevation_ft);
  if (e.runway_elevation_ft < kLowestRunwayFt || e.runway_elevation_ft > kHighestRunwayFt)
    r.fail(*t.get("runway_elevation_ft"), fmt::format("runway_elevation_ft is the runway above sea level, {:g} to {:g} ft",
                                                      kLowestRunwayFt, kHighestRunwayFt));
  if (const toml::node* n = t.get("navaid_outage_s")) e.navaid_outage_s = read_window(r, *n, "navaid_outage_s");
  read_errors(t, e.errors);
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

void read_aircraft(const Reader& r, const toml::table& t, AircraftChoice& a) {
  r.keys(t, {"nose_wheel_z_ft", "main_wheel_z_ft"}, "[aircraft]");
  for (auto [key, out] : {std::pair{"nose_wheel_z_ft", &a.nose_wheel_z_ft}, std::pair{"main_wheel_z_ft", &a.main_wheel_z_ft}}) {
    const toml::node* n = t.get(key);
    if (!n) continue;
    const double z = r.number(*n, key);
    if (!aircraft::valid_wheel_height(z))
      r.fail(*n, fmt::format("'{}' is the tyre's height below the CG: above 0, at most {:g} ft", key,
                             aircraft::kWheelHeightMaxFt));
    *out = z;
  }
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
        else if (routine.str() == "stl") c.cells = r.cells(*r.table(*forms, "stl"));
        else c.forms[std::string(routine.str())] = r.form(form);
      }
    } else {
      r.fail(node, "a configuration is a form (\"fixed\") or a table { default = \"fixed\", ROUTINE = \"1819\", stl = { CELL = value } }");
    }
    configs.push_back(std::move(c));
  }
  return configs;
}

constexpr std::array<std::pair<std::string_view, double TouchdownTolerance::*>, 4> kTouchdownKeys{{
    {"x_ft", &TouchdownTolerance::x_ft},
    {"y_ft", &TouchdownTolerance::y_ft},
    {"sink_fps", &TouchdownTolerance::sink_fps},
    {"time_s", &TouchdownTolerance::time_s}}};

// Every key is required: a tolerance left out would otherwise read as zero, or as no bound at all.
TouchdownTolerance read_touchdown(const Reader& r, const toml::table& t) {
  r.keys(t, {"x_ft", "y_ft", "sink_fps", "time_s"}, "[tolerance] touchdown");
  TouchdownTolerance out;
  for (const auto& [key, field] : kTouchdownKeys) {
    const toml::node* n = t.get(key);
    if (!n) r.fail(t, fmt::format("touchdown needs '{}' (x_ft, y_ft, sink_fps and time_s)", key));
    out.*field = r.number(*n, key);
    if (out.*field < 0) r.fail(*n, "a tolerance is 0 or more");
  }
  return out;
}

void read_tolerances(const Reader& r, const toml::table& t, Tolerances& tol) {
  r.keys(t, {"lsb", "cells", "trajectory", "touchdown"}, "[tolerance]");
  if (const toml::table* touchdown = r.table(t, "touchdown")) tol.touchdown = read_touchdown(r, *touchdown);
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

void read_compare(const Reader& r, const toml::table& t, CompareSettings& c) {
  r.keys(t, {"navigation_from_s"}, "[compare]");
  r.number(t, "navigation_from_s", c.navigation_from_s);
  if (c.navigation_from_s < 0) r.fail(*t.get("navigation_from_s"), "navigation_from_s is a time, 0 or more");
}

template <class Enum, std::size_t N>
Enum choice(const Reader& r, const toml::node& n, const std::array<Enum, N>& values, std::string_view (*name)(Enum),
            std::string_view key) {
  std::string list;
  for (Enum v : values) {
    if (n.value<std::string_view>() == name(v)) return v;
    list += (list.empty() ? "" : ", ") + std::string(name(v));
  }
  r.fail(n, fmt::format("'{}' is one of {}", key, list));
}

constexpr std::array kPrintKinds{PrintKind::trim,     PrintKind::basic_commons, PrintKind::initial_condition,
                                 PrintKind::avionics, PrintKind::message,       PrintKind::dynamic_check};
constexpr std::array kPhases{Phase::ic, Phase::trim, Phase::operate};

void read_outputs(const Reader& r, const toml::table& t, Outputs& o) {
  r.keys(t, {"dynamic_print_s", "time_history_s", "time_history_end_s", "history_cells"}, "[output]");
  const auto time = [&](std::string_view key, std::optional<double>& out) {
    if (const toml::node* n = t.get(key)) {
      out = r.number(*n, key);
      if (*out < 0) r.fail(*n, fmt::format("'{}' is a time, 0 or more", key));
    }
  };
  time("dynamic_print_s", o.dynamic_print_s);
  time("time_history_s", o.time_history_s);
  time("time_history_end_s", o.time_history_end_s);
  if (const toml::node* n = t.get("history_cells")) {
    const toml::array* list = n->as_array();
    if (!list) r.fail(*n, "'history_cells' is a list of STL cell names");
    for (const toml::node& cell : *list) {
      if (!cell.is_string()) r.fail(cell, "'history_cells' is a list of STL cell names");
      o.history_cells.emplace_back(*cell.value<std::string_view>());
    }
    o.history_cells_pos = r.pos(*n);
  }
}

std::vector<Print> read_prints(const Reader& r, const toml::node& node) {
  const toml::array* list = node.as_array();
  if (!list) r.fail(node, "'print' is an array of tables: [[print]]");
  std::vector<Print> prints;
  for (const toml::node& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) r.fail(item, "each [[print]] is a table");
    r.keys(*t, {"what", "phase", "time_s", "text"}, "[[print]]");
    Print p;
    p.pos = r.pos(item);
    const toml::node* what = t->get("what");
    if (!what) r.fail(item, "a print needs what = \"initial_condition\" (or trim, basic_commons, avionics, message, dynamic_check)");
    p.kind = choice(r, *what, kPrintKinds, print_kind_name, "what");
    if (const toml::node* phase = t->get("phase")) p.phase = choice(r, *phase, kPhases, phase_name, "phase");
    r.number(*t, "time_s", p.time_s);
    if (p.time_s < 0) r.fail(*t->get("time_s"), "time_s is 0 or more");
    if (t->get("time_s") && p.phase != Phase::operate) r.fail(*t->get("time_s"), "time_s belongs to phase = \"operate\"");
    p.text = r.string(*t, "text").value_or("");
    prints.push_back(std::move(p));
  }
  return prints;
}

// [[waypoint]]: the reference trajectory's list (docs/guidance.md), checked with the geometry WPINTZ
// computes (harness/waypoints.hpp) and set as INWP and the B-3 arrays IWPXI(i) ...
constexpr double kMaxWaypointCoordinateFt = 65000;  // a leg's difference within IWPXI's word
constexpr double kMaxLegFt = 46340;                 // SQRT's domain, 2**31 squared counts
constexpr double kMaxPathFt = 131071;               // IWPLI's word at 1 per ft
constexpr double kMaxScheduleS = 13107;             // IWPTI's word at 10 per s
constexpr double kBankLimitDeg = 30;                // gnc-notes C6: R >= V**2 / (g tan phi_max)

std::string_view fault_text(WaypointFault f) {
  switch (f) {
    case WaypointFault::none: return "";
    case WaypointFault::same_place: return "it is where the waypoint before it is";
    case WaypointFault::reversal: return "the turn at it exceeds 170 deg (a reversal: no tangent points)";
    case WaypointFault::legs_too_short:
      return "the leg arriving at it is shorter than the tangent distances of its two turns (reduce a radius or "
             "move a waypoint)";
    case WaypointFault::too_steep: return "the segment arriving at it is steeper than 45 deg";
    case WaypointFault::no_speed: return "no speed to schedule the segment arriving at it";
  }
  return "";
}

Waypoint read_waypoint(const Reader& r, const toml::node& item, const toml::table& t, bool first, bool last,
                       std::optional<double>& start_s) {
  r.keys(t, {"x_ft", "y_ft", "h_ft", "radius_ft", "speed_kt", "vmin_kt", "vmax_kt", "time_s"}, "[[waypoint]]");
  Waypoint w;
  for (std::string_view key : {"x_ft", "y_ft", "h_ft", "speed_kt"})
    if (!t.get(key)) r.fail(item, fmt::format("a waypoint needs {} (x_ft, y_ft, h_ft, speed_kt; radius_ft at a turn)", key));
  r.number(t, "x_ft", w.x_ft);
  r.number(t, "y_ft", w.y_ft);
  r.number(t, "h_ft", w.h_ft);
  r.number(t, "speed_kt", w.speed_kt);
  r.number(t, "radius_ft", w.radius_ft);
  r.number(t, "vmin_kt", w.vmin_kt);
  r.number(t, "vmax_kt", w.vmax_kt);
  for (std::string_view key : {"x_ft", "y_ft"})
    if (std::abs(*t.get(key)->value<double>()) > kMaxWaypointCoordinateFt)
      r.fail(*t.get(key), fmt::format("{} is within +-{} ft of the runway origin", key, kMaxWaypointCoordinateFt));
  if (w.h_ft < 0 || w.h_ft > 30000) r.fail(*t.get("h_ft"), "h_ft is 0..30000 ft above the runway");
  if (w.speed_kt <= 0 || w.speed_kt > 300) r.fail(*t.get("speed_kt"), "speed_kt is above 0 and at most 300 kt");
  if (w.vmin_kt < 0) r.fail(*t.get("vmin_kt"), "vmin_kt is 0 or more");
  if (w.speed_kt < w.vmin_kt) r.fail(*t.get("speed_kt"), fmt::format("speed_kt is below vmin_kt ({} kt)", w.vmin_kt));
  if (const toml::node* vmax = t.get("vmax_kt"); vmax && w.speed_kt > w.vmax_kt)
    r.fail(*vmax, fmt::format("vmax_kt is below speed_kt ({} kt)", w.speed_kt));
  if (const toml::node* time = t.get("time_s")) {
    if (!first)
      r.fail(*time, "time_s belongs to the first waypoint (the start); the others are scheduled from the speed profile");
    start_s = r.number(*time, "time_s");
    if (*start_s < 0) r.fail(*time, "time_s is 0 or more");
  }
  const toml::node* radius = t.get("radius_ft");
  if (first || last) {
    if (radius) r.fail(*radius, "radius_ft belongs to a waypoint with a turn: not the first or the last");
    return w;
  }
  if (!radius) r.fail(item, "a waypoint between the first and the last needs radius_ft (its turn)");
  const double v = w.speed_kt * aircraft::kFpsPerKt;
  const double minimum = v * v / (aircraft::kGravityFps2 * std::tan(kBankLimitDeg * std::numbers::pi / 180));
  if (w.radius_ft < minimum)
    r.fail(*radius, fmt::format("radius_ft {} is too small for {} kt: a turn at {} deg of bank needs {:.0f} ft",
                                w.radius_ft, w.speed_kt, kBankLimitDeg, std::ceil(minimum)));
  return w;
}

void read_waypoints(const Reader& r, const toml::node& node, std::vector<CellValue>& cells) {
  const toml::array* list = node.as_array();
  if (!list) r.fail(node, "'waypoint' is an array of tables: [[waypoint]]");
  if (list->size() < 2) r.fail(node, "a reference trajectory has at least 2 waypoints");
  if (list->size() > static_cast<std::size_t>(kMaxWaypoints))
    r.fail(*list->get(static_cast<std::size_t>(kMaxWaypoints)),
           fmt::format("at most {} waypoints (Appendix B-3's IWPXI({}))", kMaxWaypoints, kMaxWaypoints));
  std::vector<Waypoint> waypoints;
  std::vector<const toml::node*> at;
  std::optional<double> start_s;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::node& item = *list->get(i);
    const toml::table* t = item.as_table();
    if (!t) r.fail(item, "each [[waypoint]] is a table");
    waypoints.push_back(read_waypoint(r, item, *t, i == 0, i + 1 == list->size(), start_s));
    at.push_back(&item);
  }
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    if (std::hypot(waypoints[i].x_ft - waypoints[i - 1].x_ft, waypoints[i].y_ft - waypoints[i - 1].y_ft) > kMaxLegFt)
      r.fail(*at[i], fmt::format("the leg arriving at this waypoint is longer than {} ft (WPINTZ's SQRT); add a waypoint", kMaxLegFt));
  const Trajectory t = trajectory(waypoints, start_s.value_or(0));
  if (t.fault != WaypointFault::none)
    r.fail(*at[static_cast<std::size_t>(t.fault_waypoint - 1)],
           fmt::format("waypoint {}: {}", t.fault_waypoint, fault_text(t.fault)));
  if (t.points.back().along_ft > kMaxPathFt)
    r.fail(node, fmt::format("the path is {:.0f} ft long, beyond IWPLI's {} ft", t.points.back().along_ft, kMaxPathFt));
  if (t.points.back().time_s > kMaxScheduleS)
    r.fail(node, fmt::format("the schedule ends at {:.0f} s, beyond IWPTI's {} s", t.points.back().time_s, kMaxScheduleS));
  std::vector<SourcePos> positions;
  for (const toml::node* item : at) positions.push_back(r.pos(*item));
  append_waypoint_cells(waypoints, start_s, r.pos(node), positions, cells);
}

Scenario read(const toml::table& doc, const Reader& r, const std::filesystem::path& file) {
  r.keys(doc,
         {"name", "description", "duration_s", "ic_frames", "seed", "mode", "flying", "tracing", "trim",
          "environment", "aircraft", "interface", "stl", "waypoint", "event", "configs", "tolerance", "compare", "output",
          "print", "montecarlo"},  // [montecarlo]: read by toolkit/montecarlo from the same file (docs/montecarlo.md)
         "the scenario");
  Scenario s;
  s.file = file;
  s.name = r.string(doc, "name").value_or(file.stem().string());
  s.description = r.string(doc, "description").value_or("");
  r.number(doc, "duration_s", s.duration_s);
  if (!(s.duration_s >= 0)) r.fail(*doc.get("duration_s"), "duration_s must be positive, or 0 for a run that only trims");
  std::int64_t ic = s.ic_frames;
  r.integer(doc, "ic_frames", 0, ic);
  s.ic_frames = static_cast<int>(ic);
  if (const toml::node* n = doc.get("seed")) s.seed = r.seed(*n);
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
  read_trim(r, *trim, s.trim, s.trim_in_wind);
  s.trim_pos = r.pos(*trim);
  if (const toml::table* e = r.table(doc, "environment")) read_environment(r, *e, s.environment);
  if (const toml::table* a = r.table(doc, "aircraft")) read_aircraft(r, *a, s.aircraft);
  if (const toml::table* i = r.table(doc, "interface")) read_interface(r, *i, s.interface);
  if (const toml::table* c = r.table(doc, "stl")) s.cells = r.cells(*c);
  if (const toml::node* w = doc.get("waypoint")) read_waypoints(r, *w, s.cells);
  if (const toml::node* e = doc.get("event")) s.events = read_events(r, *e);
  if (const toml::table* c = r.table(doc, "configs")) s.configs = read_configs(r, *c);
  if (s.configs.empty())
    for (Form f : kForms) s.configs.push_back(Configuration::uniform(f));
  if (const toml::table* t = r.table(doc, "tolerance")) read_tolerances(r, *t, s.tolerances);
  if (const toml::table* c = r.table(doc, "compare")) read_compare(r, *c, s.compare);
  if (const toml::table* o = r.table(doc, "output")) read_outputs(r, *o, s.outputs);
  if (const toml::node* p = doc.get("print")) s.outputs.prints = read_prints(r, *p);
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

std::string_view print_kind_name(PrintKind kind) {
  switch (kind) {
    case PrintKind::trim: return "trim";
    case PrintKind::basic_commons: return "basic_commons";
    case PrintKind::initial_condition: return "initial_condition";
    case PrintKind::avionics: return "avionics";
    case PrintKind::message: return "message";
    case PrintKind::dynamic_check: return "dynamic_check";
  }
  return "?";
}

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::ic: return "ic";
    case Phase::trim: return "trim";
    case Phase::operate: return "operate";
  }
  return "?";
}

namespace {

// TOML text for the writer: quoted strings and keys, numbers that read back to the same double.
std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}
std::string number_text(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}
std::string cell_table(const std::vector<CellValue>& cells) {
  std::map<std::string, double> last;  // a cell set twice keeps its last value, as the run does
  for (const CellValue& c : cells) last[c.cell] = c.value;
  std::string out;
  for (const auto& [cell, value] : last) out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", toml_string(cell), number_text(value));
  return "{ " + out + " }";
}

void write_trim(std::string& out, const aircraft::TrimRequest& t) {
  out += fmt::format("\n[trim]\nveq_kt = {}\nheight_ft = {}\ngamma_deg = {}\nflaps_deg = {}\npsi_deg = {}\n",
                     number_text(t.veq_kt), number_text(t.height_ft), number_text(t.gamma_deg), number_text(t.flaps_deg),
                     number_text(t.psi_deg));
  if (t.gamma_h_deg != 0) out += fmt::format("gamma_h_deg = {}\n", number_text(t.gamma_h_deg));
  out += fmt::format("x_ft = {}\ny_ft = {}\nmax_iterations = {}\n", number_text(t.x_ft), number_text(t.y_ft), t.max_iterations);
  if (t.gear_down) out += fmt::format("gear_down = {}\n", *t.gear_down);
  const aircraft::TrimLimits& l = t.limits;
  out += fmt::format("deltrim_min_rad = {}\ndeltrim_max_rad = {}\npclp_min_deg = {}\npclp_max_deg = {}\n",
                     number_text(l.deltrim_min_rad), number_text(l.deltrim_max_rad), number_text(l.pclp_min_deg),
                     number_text(l.pclp_max_deg));
  out += fmt::format("theta_min_deg = {}\ntheta_max_deg = {}\n", number_text(l.theta_min_deg), number_text(l.theta_max_deg));
}

void write_outputs(std::string& out, const Outputs& o) {
  if (o.dynamic_print_s || o.time_history_s || o.time_history_end_s || !o.history_cells.empty()) {
    out += "\n[output]\n";
    if (o.dynamic_print_s) out += fmt::format("dynamic_print_s = {}\n", number_text(*o.dynamic_print_s));
    if (o.time_history_s) out += fmt::format("time_history_s = {}\n", number_text(*o.time_history_s));
    if (o.time_history_end_s) out += fmt::format("time_history_end_s = {}\n", number_text(*o.time_history_end_s));
    if (!o.history_cells.empty()) {
      std::string list;
      for (const std::string& c : o.history_cells) list += (list.empty() ? "" : ", ") + toml_string(c);
      out += fmt::format("history_cells = [{}]\n", list);
    }
  }
  for (const Print& p : o.prints) {
    out += fmt::format("\n[[print]]\nwhat = {}\nphase = {}\n", toml_string(print_kind_name(p.kind)), toml_string(phase_name(p.phase)));
    if (p.phase == Phase::operate) out += fmt::format("time_s = {}\n", number_text(p.time_s));
    if (!p.text.empty()) out += fmt::format("text = {}\n", toml_string(p.text));
  }
}

}  // namespace

void append_waypoint_cells(const std::vector<Waypoint>& waypoints, std::optional<double> start_s, const SourcePos& list,
                           const std::vector<SourcePos>& at, std::vector<CellValue>& cells) {
  cells.push_back({"INWP", static_cast<double>(waypoints.size()), list});
  if (start_s) cells.push_back({"IWPTI(1)", *start_s, at[0]});
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& w = waypoints[i];
    const auto set = [&](std::string_view array, double value) {
      cells.push_back({fmt::format("{}({})", array, i + 1), value, at[i]});
    };
    set("IWPXI", w.x_ft);
    set("IWPYI", w.y_ft);
    set("IWPZI", w.h_ft);
    set("IWPRI", w.radius_ft);
    set("IWPVI", w.speed_kt);
    set("IWPVMN", w.vmin_kt);
    set("IWPVMX", w.vmax_kt);
  }
}

namespace {

// The seed as the reader takes it: an integer up to 2^63 - 1, a string of its digits above.
std::string seed_text(std::uint64_t seed) {
  return seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) ? fmt::format("\"{}\"", seed)
                                                                                      : std::to_string(seed);
}

}  // namespace

std::string write_scenario(const Scenario& s) {
  std::string out = fmt::format("name = {}\n", toml_string(s.name));
  if (!s.description.empty()) out += fmt::format("description = {}\n", toml_string(s.description));
  out += fmt::format("duration_s = {}\nic_frames = {}\nseed = {}\nmode = {}\ntracing = {}\n", number_text(s.duration_s),
                     s.ic_frames, seed_text(s.seed), toml_string(mode_name(s.mode)),
                     toml_string(s.tracing == Tracing::off ? "off" : "record"));
  if (!s.flying.empty()) out += fmt::format("flying = {}\n", toml_string(s.flying));
  write_trim(out, s.trim);
  if (!s.trim_in_wind) out += "in_wind = false\n";
  out += "\n[environment]\n";
  static constexpr std::array<std::string_view, 3> kSeverity{"light", "moderate", "severe"};
  out += fmt::format("turbulence = {}\nwind_kt = {}\n",
                     toml_string(s.environment.turbulence ? kSeverity.at(static_cast<std::size_t>(*s.environment.turbulence)) : "none"),
                     number_text(s.environment.wind_kt));
  if (s.environment.wind_from_deg != 0) out += fmt::format("wind_from_deg = {}\n", number_text(s.environment.wind_from_deg));
  if (s.environment.runway_elevation_ft != 0)
    out += fmt::format("runway_elevation_ft = {}\n", number_text(s.environment.runway_elevation_ft));
  if (const auto& w = s.environment.navaid_outage_s)
    out += fmt::format("navaid_outage_s = [{}, {}]\n", number_text((*w)[0]), number_text((*w)[1]));
  out += write_errors(s.environment.errors);
  if (s.aircraft.nose_wheel_z_ft || s.aircraft.main_wheel_z_ft) out += "\n[aircraft]\n";
  if (const auto z = s.aircraft.nose_wheel_z_ft) out += fmt::format("nose_wheel_z_ft = {}\n", number_text(*z));
  if (const auto z = s.aircraft.main_wheel_z_ft) out += fmt::format("main_wheel_z_ft = {}\n", number_text(*z));
  out += fmt::format("\n[interface]\ndelay_in_frames = {}\ndelay_out_frames = {}\nflaps = {}\n", s.interface.delay_in_frames,
                     s.interface.delay_out_frames, toml_string(s.interface.flaps == FlapCommand::held ? "held" : "avionics"));
  if (!s.cells.empty()) {
    out += "\n[stl]\n";
    std::map<std::string, double> last;
    for (const CellValue& c : s.cells) last[c.cell] = c.value;
    for (const auto& [cell, value] : last) out += fmt::format("{} = {}\n", toml_string(cell), number_text(value));
  }
  for (const Event& e : s.events) {
    out += "\n[[event]]\n";
    if (e.cycle) out += fmt::format("cycle = {}\n", *e.cycle);
    else out += fmt::format("time_s = {}\n", number_text(e.time_s));
    out += fmt::format("set = {}\n", cell_table(e.set));
  }
  // The reader's default configurations (float, fixed, 1819) are left to it: a [configs] table reads
  // back in name order, which would put 1819 first (found by tests/fuzz).
  const bool defaults = s.configs.size() == kForms.size() &&
                        std::equal(s.configs.begin(), s.configs.end(), kForms.begin(), [](const Configuration& c, Form f) {
                          return c.name == form_name(f) && c.default_form == f && c.forms.empty();
                        });
  if (!defaults) out += "\n[configs]\n";
  for (const Configuration& c : defaults ? std::vector<Configuration>{} : s.configs) {
    std::string forms = fmt::format("default = {}", toml_string(form_name(c.default_form)));
    for (const auto& [routine, form] : c.forms) forms += fmt::format(", {} = {}", toml_string(routine), toml_string(form_name(form)));
    if (!c.cells.empty()) forms += ", stl = " + cell_table(c.cells);
    out += fmt::format("{} = {{ {} }}\n", toml_string(c.name), forms);
  }
  out += fmt::format("\n[tolerance]\nlsb = {}\n", number_text(s.tolerances.lsb));
  const auto map = [](const std::map<std::string, double, std::less<>>& m) {
    std::string t;
    for (const auto& [k, v] : m) t += fmt::format("{}{} = {}", t.empty() ? "" : ", ", toml_string(k), number_text(v));
    return "{ " + t + " }";
  };
  if (!s.tolerances.cells.empty()) out += fmt::format("cells = {}\n", map(s.tolerances.cells));
  if (!s.tolerances.trajectory.empty()) out += fmt::format("trajectory = {}\n", map(s.tolerances.trajectory));
  if (const auto& td = s.tolerances.touchdown) {
    std::string t;
    for (const auto& [key, field] : kTouchdownKeys) t += fmt::format("{}{} = {}", t.empty() ? "" : ", ", key, number_text((*td).*field));
    out += fmt::format("touchdown = {{ {} }}\n", t);
  }
  if (s.compare.navigation_from_s != 0)
    out += fmt::format("\n[compare]\nnavigation_from_s = {}\n", number_text(s.compare.navigation_from_s));
  write_outputs(out, s.outputs);
  return out;
}

Scenario parse_scenario(std::string_view text, const std::filesystem::path& name) {
  const Reader reader;
  try {
    const toml::table doc = toml::parse(text, name.string());
    return read(doc, reader, name);
  } catch (const toml::parse_error& e) {
    throw SourceError(Reader::pos(e.source()), std::string(e.description()));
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
