#include "montecarlo/spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "aircraft/core/aircraft.hpp"
#include "support/toml_reader.hpp"

namespace sharp::montecarlo {

namespace {

using harness::Scenario;

// A numeric target: the scenario value a draw is added to, and the least value the sum may take.
struct NumericTarget {
  std::string_view name;
  double& (*value)(Scenario&);
  double floor;
};
constexpr double kNoFloor = -std::numeric_limits<double>::infinity();
const std::array<NumericTarget, 7> kNumericTargets{{
    {"trim.x_ft", [](Scenario& s) -> double& { return s.trim.x_ft; }, kNoFloor},
    {"trim.y_ft", [](Scenario& s) -> double& { return s.trim.y_ft; }, kNoFloor},
    {"trim.height_ft", [](Scenario& s) -> double& { return s.trim.height_ft; }, 0.0},
    {"trim.veq_kt", [](Scenario& s) -> double& { return s.trim.veq_kt; }, 1.0},
    {"trim.gamma_deg", [](Scenario& s) -> double& { return s.trim.gamma_deg; }, -90.0},
    {"trim.psi_deg", [](Scenario& s) -> double& { return s.trim.psi_deg; }, kNoFloor},
    {"environment.wind_kt", [](Scenario& s) -> double& { return s.environment.wind_kt; }, 0.0},
}};
constexpr std::string_view kTurbulence = "environment.turbulence";
// environment.mls.azimuth.bias_deg and the other numeric terms of the navaid and sensor errors
// (harness/navaid_errors.hpp), and environment.CHANNEL.noise_scale, a factor on a channel's noise.
constexpr std::string_view kEnvironmentPrefix = "environment.";
constexpr std::string_view kNoiseScale = ".noise_scale";

const harness::ErrorTerm* error_term(std::string_view target) {
  if (!target.starts_with(kEnvironmentPrefix)) return nullptr;
  const harness::ErrorTerm* t = harness::find_error_term(target.substr(kEnvironmentPrefix.size()));
  return t && !t->is_switch ? t : nullptr;
}

// The channel whose noise the target scales, or empty.
std::string noise_channel(std::string_view target) {
  if (!target.starts_with(kEnvironmentPrefix) || !target.ends_with(kNoiseScale)) return "";
  const std::string channel(target.substr(kEnvironmentPrefix.size(), target.size() - kEnvironmentPrefix.size() - kNoiseScale.size()));
  const auto& all = harness::noise_channels();
  return std::find(all.begin(), all.end(), channel) == all.end() ? "" : channel;
}
constexpr std::string_view kCellPrefix = "stl.";
constexpr std::array<std::string_view, 4> kTurbulenceValues{"none", "light", "moderate", "severe"};

const NumericTarget* numeric_target(std::string_view name) {
  const auto it = std::find_if(kNumericTargets.begin(), kNumericTargets.end(),
                               [&](const NumericTarget& t) { return t.name == name; });
  return it == kNumericTargets.end() ? nullptr : &*it;
}

std::string known_targets() {
  std::string list;
  for (const NumericTarget& t : kNumericTargets) list += std::string(t.name) + ", ";
  return list + std::string(kTurbulence) +
         ", stl.CELL, environment.TERM (a numeric term of the navaid and sensor errors, e.g. "
         "environment.mls.azimuth.bias_deg), environment.CHANNEL.noise_scale (e.g. environment.tacan.bearing.noise_scale)";
}

class Reader : public TomlReader {
 public:
  std::optional<double> number(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const auto v = n->value<double>();
    if (!v || !std::isfinite(*v)) fail(*n, fmt::format("'{}' must be a finite number", key));
    return *v;
  }
  std::uint64_t integer(const toml::node& n, std::string_view key, std::int64_t low) const {
    const auto v = n.value_exact<std::int64_t>();
    if (!v) fail(n, fmt::format("'{}' must be an integer", key));
    if (*v < low) fail(n, fmt::format("'{}' must be at least {}", key, low));
    return static_cast<std::uint64_t>(*v);
  }
  const toml::array& array(const toml::node& n, std::string_view key) const {
    const toml::array* a = n.as_array();
    if (!a || a->empty()) fail(n, fmt::format("'{}' is a non-empty array", key));
    return *a;
  }
  std::string string(const toml::node& n, std::string_view what) const {
    if (!n.is_string()) fail(n, fmt::format("{} is a string", what));
    return std::string(*n.value<std::string_view>());
  }
};

constexpr double kLargest = std::numeric_limits<double>::max();

// The probability that a normal(mean, sigma) draw falls in [min, max] and is a finite double: what
// truncated_normal keeps. Dividing by sigma before sqrt(2) keeps a sigma near the largest double finite.
double normal_mass(const Dispersion& d) {
  const auto cdf = [&](double x) { return 0.5 * std::erfc(-((x - d.mean) / d.sigma) / std::sqrt(2.0)); };
  return cdf(std::min(d.max, kLargest)) - cdf(std::max(d.min, -kLargest));
}

void read_distribution(const Reader& r, const toml::table& t, const toml::node& item, Dispersion& d) {
  const std::string kind = t.get("distribution") ? r.string(*t.get("distribution"), "distribution") : "normal";
  const auto mean = r.number(t, "mean"), sigma = r.number(t, "sigma");
  const auto min = r.number(t, "min"), max = r.number(t, "max");
  d.min = min.value_or(d.min);
  d.max = max.value_or(d.max);
  const auto only = [&](std::initializer_list<std::string_view> keys) {
    r.keys(t, keys, fmt::format("a {} dispersion", kind));
  };
  if (min && max && !(*min < *max)) r.fail(*t.get("max"), fmt::format("impossible bounds: max {} is not above min {}", *max, *min));
  if (kind == "normal") {
    only({"target", "distribution", "mean", "sigma", "min", "max"});
    if (!sigma || !(*sigma > 0)) r.fail(sigma ? *t.get("sigma") : item, "a normal dispersion needs sigma > 0");
    d.mean = mean.value_or(0);
    d.sigma = *sigma;
    // Below this, truncation by rejection would draw thousands of times per run: the bounds are a
    // mistake rather than a distribution.
    if (normal_mass(d) < 1e-3)
      r.fail(item, fmt::format("impossible bounds: [{}, {}] holds {:.2g} of normal(mean {}, sigma {})", d.min, d.max,
                               normal_mass(d), d.mean, d.sigma));
  } else if (kind == "uniform") {
    only({"target", "distribution", "min", "max"});
    if (!min || !max) r.fail(item, "a uniform dispersion needs min and max");
    // draw() scales a uniform [0, 1) by the width: an infinite width would draw infinities.
    if (!std::isfinite(*max - *min))
      r.fail(*t.get("max"), fmt::format("impossible bounds: [{}, {}] is wider than the largest double", *min, *max));
    d.distribution = Distribution::uniform;
  } else if (kind == "choice") {
    only({"target", "distribution", "values"});
    d.distribution = Distribution::choice;
    const toml::node* values = t.get("values");
    if (!values) r.fail(item, "a choice dispersion needs values = [...]");
    for (const toml::node& v : r.array(*values, "values")) d.values.push_back(r.string(v, "a choice value"));
  } else {
    r.fail(*t.get("distribution"), "distribution is normal, uniform or choice");
  }
}

// The least and the largest draw of a numeric dispersion: its bounds, within 40 sigma of a normal's
// mean (random::Stream::normal never goes beyond 14.3: its tail's uniform is at least 2^-54), and
// within the doubles (truncated_normal draws again on an overflow).
struct Reach {
  double low, high;
};
Reach reach(const Dispersion& d) {
  double low = d.min, high = d.max;
  if (d.distribution == Distribution::normal) {
    low = std::max(low, d.mean - 40 * d.sigma);
    high = std::min(high, d.mean + 40 * d.sigma);
  }
  return {std::max(low, -kLargest), std::min(high, kLargest)};
}

// What a run flies, base + draw, stays at or above the target's floor and is a finite double.
void check_sum(const Reader& r, const toml::node& item, const Dispersion& d, double base, double floor) {
  if (base + d.min < floor)
    r.fail(item, fmt::format("impossible bounds: {} = {} {:+} can go below {}; give min >= {}", d.target, base, d.min,
                             floor, floor - base));
  const Reach draws = reach(d);
  if (!std::isfinite(base + draws.low) || !std::isfinite(base + draws.high))
    r.fail(item, fmt::format("impossible bounds: {} = {} plus a draw in [{}, {}] overflows a double", d.target, base,
                             draws.low, draws.high));
}

// The target exists, takes this kind of distribution, and its bounds keep it physical.
void check_target(const Reader& r, const toml::table& t, const toml::node& item, const Dispersion& d,
                  const Scenario& scenario, const ProgramCells& cells) {
  const toml::node& at = *t.get("target");
  if (d.target == kTurbulence) {
    if (d.distribution != Distribution::choice)
      r.fail(item, "environment.turbulence takes distribution = \"choice\", values = [\"none\", \"light\", ...]");
    for (std::size_t i = 0; i < d.values.size(); ++i)
      if (std::find(kTurbulenceValues.begin(), kTurbulenceValues.end(), d.values[i]) == kTurbulenceValues.end())
        r.fail(*t.get("values")->as_array()->get(i), "a turbulence intensity is none, light, moderate or severe");
    return;
  }
  if (d.distribution == Distribution::choice) r.fail(item, fmt::format("{} takes a normal or uniform distribution", d.target));
  if (d.target.starts_with(kCellPrefix)) {
    const std::string_view cell = std::string_view(d.target).substr(kCellPrefix.size());
    if (!cells.find(cell)) r.fail(at, fmt::format("the STL common block has no cell {}", cell));
    return;
  }
  if (const harness::ErrorTerm* term = error_term(d.target)) {
    check_sum(r, item, d, harness::term_value(scenario.environment.errors, *term), term->floor);
    return;
  }
  if (const std::string channel = noise_channel(d.target); !channel.empty()) {
    if (d.min < 0)
      r.fail(item, fmt::format("impossible bounds: {} is a factor on the noise sigmas and can go below 0; give min >= 0",
                               d.target));
    // Scaled by the largest factor a draw can be, every sigma stays a finite double.
    harness::NavaidErrors scaled = scenario.environment.errors;
    const double largest = reach(d).high;
    harness::scale_noise(scaled, channel, largest);
    for (const auto& [path, value] : scaled.terms)
      if (!std::isfinite(value))
        r.fail(item, fmt::format("impossible bounds: {} up to {} makes {} overflow a double", d.target, largest, path));
    return;
  }
  const NumericTarget* target = numeric_target(d.target);
  if (!target) r.fail(at, fmt::format("unknown dispersion target '{}' (known: {})", d.target, known_targets()));
  Scenario copy = scenario;
  check_sum(r, item, d, target->value(copy), target->floor);
}

std::vector<Dispersion> read_dispersions(const Reader& r, const toml::node& node, const Scenario& scenario,
                                         const ProgramCells& cells) {
  std::vector<Dispersion> out;
  for (const toml::node& item : r.array(node, "dispersion")) {
    const toml::table* t = item.as_table();
    if (!t) r.fail(item, "each [[montecarlo.dispersion]] is a table");
    Dispersion d;
    d.pos = r.pos(item.source());
    if (!t->get("target")) r.fail(item, "a dispersion needs target = \"trim.x_ft\" (or another target)");
    d.target = r.string(*t->get("target"), "target");
    if (std::any_of(out.begin(), out.end(), [&](const Dispersion& o) { return o.target == d.target; }))
      r.fail(*t->get("target"), fmt::format("{} is dispersed twice", d.target));
    read_distribution(r, *t, item, d);
    check_target(r, *t, item, d, scenario, cells);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<std::size_t> read_variables(const Reader& r, const toml::node& node) {
  std::vector<std::size_t> out;
  for (const toml::node& v : r.array(node, "variables")) {
    const std::string name = r.string(v, "a variable");
    const auto it = std::find_if(kVariables.begin(), kVariables.end(), [&](const Variable& k) { return k.name == name; });
    if (it == kVariables.end()) {
      std::string list;
      for (const Variable& k : kVariables) list += (list.empty() ? "" : ", ") + std::string(k.name);
      r.fail(v, fmt::format("unknown variable '{}' (known: {})", name, list));
    }
    out.push_back(static_cast<std::size_t>(it - kVariables.begin()));
  }
  return out;
}

// The cells must be recorded by the run (read or written by a routine), to be timed frame by frame.
std::vector<std::string> read_transitions(const Reader& r, const toml::node& node, const ProgramCells& cells) {
  std::vector<std::string> out;
  const std::vector<int>& recorded = cells.recorded;
  for (const toml::node& v : r.array(node, "transitions")) {
    std::string name = r.string(v, "a transition");
    const Transition t = parse_transition(name);
    if (t.value && !std::isfinite(*t.value))
      r.fail(v, fmt::format("a transition is CELL or CELL=VALUE, VALUE a number, not '{}'", name));
    const auto cell = cells.find(t.cell);
    if (!cell) r.fail(v, fmt::format("the STL common block has no cell {}", t.cell));
    if (std::find(recorded.begin(), recorded.end(), *cell) == recorded.end())
      r.fail(v, fmt::format("no routine reads or writes {}: a run does not record it", t.cell));
    if (std::find(out.begin(), out.end(), name) != out.end()) r.fail(v, fmt::format("{} is timed twice", name));
    out.push_back(std::move(name));
  }
  return out;
}

TouchdownZone read_zone(const Reader& r, const toml::node& node) {
  const toml::table* t = node.as_table();
  if (!t) r.fail(node, "touchdown_zone is a table { x_min_ft, x_max_ft, sink_max_fps [, first_contact] }");
  r.keys(*t, {"x_min_ft", "x_max_ft", "sink_max_fps", "first_contact"}, "touchdown_zone");
  const auto need = [&](std::string_view key) {
    const auto v = r.number(*t, key);
    if (!v) r.fail(node, fmt::format("touchdown_zone needs '{}' (x_min_ft, x_max_ft and sink_max_fps)", key));
    return *v;
  };
  TouchdownZone z{need("x_min_ft"), need("x_max_ft"), need("sink_max_fps")};
  if (const toml::node* n = t->get("first_contact")) {
    if (!n->is_boolean()) r.fail(*n, "first_contact is true or false");
    z.first_contact = *n->value<bool>();
  }
  if (!(z.x_min_ft < z.x_max_ft)) r.fail(*t->get("x_max_ft"), "x_max_ft is above x_min_ft");
  if (!(z.sink_max_fps > 0)) r.fail(*t->get("sink_max_fps"), "sink_max_fps is above 0");
  return z;
}

std::vector<double> read_points(const Reader& r, const toml::node& node, PointAxis axis, double duration_s) {
  std::vector<double> out;
  for (const toml::node& p : r.array(node, axis == PointAxis::time ? "points_s" : "points_x_ft")) {
    const auto t = p.value<double>();
    if (!t || !std::isfinite(*t)) r.fail(p, axis == PointAxis::time ? "a point is a time in seconds" : "a point is a position along x in feet");
    if (axis == PointAxis::time && (*t < 0 || *t >= duration_s))
      r.fail(p, fmt::format("a point is a time in [0, {}) s, the scenario's operate time", duration_s));
    if (!out.empty() && *t <= out.back()) r.fail(p, "the points are in increasing order");
    out.push_back(*t);
  }
  return out;
}

// Ten points, evenly spaced over the operate time, the last one frame before its end.
std::vector<double> default_points(double duration_s) {
  std::vector<double> out;
  const double last = std::max(0.0, duration_s - aircraft::kCycleSeconds);
  for (int i = 1; i <= 10; ++i) out.push_back(std::round(last * i / 10.0 / aircraft::kCycleSeconds) * aircraft::kCycleSeconds);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double truncated_normal(const Dispersion& d, random::Stream& s) {
  // The bounds hold at least 1e-3 of the mass (parse_spec), so this ends in 1000 draws on average.
  // Without a bound, a sigma near the largest double overflows to an infinity, which is no draw.
  for (;;) {
    const double x = d.mean + d.sigma * s.normal();
    if (x >= d.min && x <= d.max && std::isfinite(x)) return x;
  }
}

}  // namespace

Spec parse_spec(std::string_view text, const std::filesystem::path& file, const Scenario& scenario,
                const ProgramCells& cells) {
  const Reader r;
  toml::table doc;
  try {
    doc = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw SourceError(r.pos(e.source()), std::string(e.description()));
  }
  Spec spec;
  spec.seed = scenario.seed;
  spec.points = default_points(scenario.duration_s);
  for (std::size_t i = 0; i < kStatVariables; ++i) spec.variables.push_back(i);
  const toml::node* node = doc.get("montecarlo");
  if (!node) return spec;
  const toml::table* t = node->as_table();
  if (!t) r.fail(*node, "'montecarlo' must be a table");
  r.keys(*t, {"runs", "seed", "points_s", "points_x_ft", "variables", "dispersion", "transitions",
                "touchdown_zone"},
         "[montecarlo]");
  if (const toml::node* n = t->get("runs")) spec.runs = r.integer(*n, "runs", 1);
  if (const toml::node* n = t->get("seed")) spec.seed = r.integer(*n, "seed", 0);
  const toml::node* times = t->get("points_s");
  const toml::node* positions = t->get("points_x_ft");
  if (times && positions) r.fail(*positions, "the points are times (points_s) or positions (points_x_ft), not both");
  if (times) spec.points = read_points(r, *times, PointAxis::time, scenario.duration_s);
  if (positions) {
    spec.axis = PointAxis::x;
    spec.points = read_points(r, *positions, PointAxis::x, scenario.duration_s);
  }
  if (const toml::node* n = t->get("variables")) spec.variables = read_variables(r, *n);
  if (const toml::node* n = t->get("dispersion")) spec.dispersions = read_dispersions(r, *n, scenario, cells);
  if (const toml::node* n = t->get("transitions")) spec.transitions = read_transitions(r, *n, cells);
  if (const toml::node* n = t->get("touchdown_zone")) spec.zone = read_zone(r, *n);
  return spec;
}

Transition parse_transition(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) return {text, std::nullopt};
  const std::string value = text.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  const bool number = !value.empty() && end == value.c_str() + value.size();
  return {text.substr(0, eq), number ? v : std::numeric_limits<double>::quiet_NaN()};
}

std::vector<double> draw(const Spec& spec, random::Seed run_seed) {
  std::vector<double> out;
  for (const Dispersion& d : spec.dispersions) {
    random::Stream s(run_seed, random::stream_id("montecarlo." + d.target));
    switch (d.distribution) {
      case Distribution::normal: out.push_back(truncated_normal(d, s)); break;
      case Distribution::uniform: out.push_back(d.min + (d.max - d.min) * s.uniform()); break;
      case Distribution::choice:
        out.push_back(std::floor(s.uniform() * static_cast<double>(d.values.size())));
        break;
    }
  }
  return out;
}

std::string_view dispersed_cell(const Dispersion& d) {
  return d.target.starts_with(kCellPrefix) ? std::string_view(d.target).substr(kCellPrefix.size()) : std::string_view();
}

void apply_to_scenario(const Dispersion& d, double drawn, Scenario& scenario) {
  using aircraft::environment::TurbulenceSeverity;
  if (d.target == kTurbulence) {
    const std::string& v = d.values[static_cast<std::size_t>(drawn)];
    if (v == "none") scenario.environment.turbulence.reset();
    else if (v == "light") scenario.environment.turbulence = TurbulenceSeverity::light;
    else if (v == "moderate") scenario.environment.turbulence = TurbulenceSeverity::moderate;
    else scenario.environment.turbulence = TurbulenceSeverity::severe;
  } else if (const harness::ErrorTerm* term = error_term(d.target)) {
    harness::NavaidErrors& e = scenario.environment.errors;
    e.terms[term->path] = harness::term_value(e, *term) + drawn;
  } else if (const std::string channel = noise_channel(d.target); !channel.empty()) {
    harness::scale_noise(scenario.environment.errors, channel, drawn);
  } else {
    numeric_target(d.target)->value(scenario) += drawn;
  }
}

std::string drawn_text(const Dispersion& d, double drawn) {
  if (d.distribution == Distribution::choice) return d.values[static_cast<std::size_t>(drawn)];
  return fmt::format("{}", drawn);
}

}  // namespace sharp::montecarlo
