#include "harness/navaid_errors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "harness/navaid_errors_toml.hpp"
#include "support/error.hpp"
#include "support/toml_reader.hpp"

namespace sharp::harness {

namespace {

namespace env = aircraft::environment;
using env::EnvironmentConfig;
using env::ErrorSpec;
using aircraft::kRadPerDeg;

constexpr double kNoFloor = -std::numeric_limits<double>::infinity();
constexpr std::array<std::string_view, 4> kNavaids{"mls", "tacan", "vor", "sensors"};

// A channel whose errors are an ErrorSpec, in the file's unit.
struct SpecChannel {
  std::string_view path;
  std::string_view unit;
  double per_unit;  // the environment's units per file unit
  ErrorSpec& (*spec)(EnvironmentConfig&);
};
const std::array<SpecChannel, 15> kSpecChannels{{
    {"mls.azimuth", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.mls.azimuth; }},
    {"mls.el2", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.mls.elevation[env::kEl2]; }},
    {"mls.el3", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.mls.elevation[env::kEl3]; }},
    {"mls.dme", "ft", 1, [](EnvironmentConfig& c) -> ErrorSpec& { return c.mls.dme; }},
    {"sensors.accel_x", "fps2", 1, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.accelerometer[0]; }},
    {"sensors.accel_y", "fps2", 1, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.accelerometer[1]; }},
    {"sensors.accel_z", "fps2", 1, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.accelerometer[2]; }},
    {"sensors.phi", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.attitude[0]; }},
    {"sensors.theta", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.attitude[1]; }},
    {"sensors.psi", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.attitude[2]; }},
    {"sensors.p", "dps", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.rate_gyro[0]; }},
    {"sensors.q", "dps", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.rate_gyro[1]; }},
    {"sensors.r", "dps", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.rate_gyro[2]; }},
    {"sensors.heading", "deg", kRadPerDeg, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.heading; }},
    {"sensors.radar_altitude", "ft", 1, [](EnvironmentConfig& c) -> ErrorSpec& { return c.sensors.radar_altimeter; }},
}};

// A term of an ErrorSpec: `physical` ones are in the channel's unit (and named with it), the others
// are fractions of the true value or rates.
struct SpecField {
  std::string_view name;
  bool physical;
  double floor;
  bool bias;
  double& (*get)(ErrorSpec&);
};
const std::array<SpecField, 8> kSpecFields{{
    {"bias", true, kNoFloor, true, [](ErrorSpec& s) -> double& { return s.bias.value; }},
    {"bias_sigma", true, 0, false, [](ErrorSpec& s) -> double& { return s.bias.sigma; }},
    {"scale_factor", false, kNoFloor, false, [](ErrorSpec& s) -> double& { return s.scale_factor.value; }},
    {"scale_factor_sigma", false, 0, false, [](ErrorSpec& s) -> double& { return s.scale_factor.sigma; }},
    {"gm_sigma", true, 0, false, [](ErrorSpec& s) -> double& { return s.correlated.sigma; }},
    {"gm_bandwidth_rps", false, 0, false, [](ErrorSpec& s) -> double& { return s.correlated.bandwidth_rps; }},
    {"white_sigma", true, 0, false, [](ErrorSpec& s) -> double& { return s.white_sigma; }},
    {"quantum", true, 0, false, [](ErrorSpec& s) -> double& { return s.quantum; }},
}};

// A term outside the ErrorSpecs: TACAN's own parameters (the report's names and units) and the
// noise switches.
struct PlainTerm {
  std::string_view path;
  std::string_view unit;
  double floor;
  bool is_switch;
  bool bias;
  double (*get)(const EnvironmentConfig&);
  void (*set)(EnvironmentConfig&, double);
};
#define SHARP_TERM(PATH, UNIT, FLOOR, BIAS, FIELD)                                                          \
  PlainTerm {                                                                                              \
    PATH, UNIT, FLOOR, false, BIAS, [](const EnvironmentConfig& c) { return c.FIELD; },                    \
        [](EnvironmentConfig& c, double v) { c.FIELD = v; }                                                \
  }
#define SHARP_SWITCH(PATH, FIELD)                                                                           \
  PlainTerm {                                                                                              \
    PATH, "", 0, true, false, [](const EnvironmentConfig& c) { return c.FIELD ? 1.0 : 0.0; },              \
        [](EnvironmentConfig& c, double v) { c.FIELD = v != 0; }                                           \
  }
const std::array<PlainTerm, 24> kPlainTerms{{
    SHARP_SWITCH("mls.nois1", mls.nois1),
    SHARP_SWITCH("mls.nois2", mls.nois2),
    SHARP_SWITCH("mls.nois3", mls.nois3),
    SHARP_SWITCH("mls.nois4", mls.nois4),
    SHARP_TERM("tacan.gbias_deg", "deg", kNoFloor, true, tacan.gbias_deg),
    SHARP_TERM("tacan.vakgrd_deg", "deg", 0, false, tacan.vakgrd_deg),
    SHARP_TERM("tacan.sigc_deg", "deg", 0, false, tacan.sigc_deg),
    SHARP_TERM("tacan.omegal_rps", "rad/s", 0, false, tacan.omegal_rps),
    SHARP_TERM("tacan.dmbias_ft", "ft", kNoFloor, true, tacan.dmbias_ft),
    SHARP_TERM("tacan.dmeb_ft", "ft", 0, false, tacan.dmeb_ft),
    SHARP_TERM("tacan.omegas_rps", "rad/s", 0, false, tacan.omegas_rps),
    SHARP_TERM("tacan.dt12_s", "s", 0, false, tacan.dt12_s),
    SHARP_SWITCH("tacan.inois4", tacan.inois4),
    SHARP_SWITCH("tacan.inois5", tacan.inois5),
    // vor: the VOR/DME station's, in the TACAN's terms (the radial for the bearing, the DME for the range)
    SHARP_TERM("vor.gbias_deg", "deg", kNoFloor, true, vor.gbias_deg),
    SHARP_TERM("vor.vakgrd_deg", "deg", 0, false, vor.vakgrd_deg),
    SHARP_TERM("vor.sigc_deg", "deg", 0, false, vor.sigc_deg),
    SHARP_TERM("vor.omegal_rps", "rad/s", 0, false, vor.omegal_rps),
    SHARP_TERM("vor.dmbias_ft", "ft", kNoFloor, true, vor.dmbias_ft),
    SHARP_TERM("vor.dmeb_ft", "ft", 0, false, vor.dmeb_ft),
    SHARP_TERM("vor.omegas_rps", "rad/s", 0, false, vor.omegas_rps),
    SHARP_TERM("vor.dt12_s", "s", 0, false, vor.dt12_s),
    SHARP_SWITCH("vor.inois4", vor.inois4),
    SHARP_SWITCH("vor.inois5", vor.inois5),
}};
#undef SHARP_TERM
#undef SHARP_SWITCH

// Every term, and where it lives.
struct Term {
  ErrorTerm term;
  const SpecChannel* channel = nullptr;
  const SpecField* field = nullptr;
  const PlainTerm* plain = nullptr;

  double get(const EnvironmentConfig& c) const {
    if (plain) return plain->get(c);
    EnvironmentConfig copy = c;
    return field->get(channel->spec(copy)) / (field->physical ? channel->per_unit : 1.0);
  }
  void set(EnvironmentConfig& c, double v) const {
    if (plain) return plain->set(c, v);
    field->get(channel->spec(c)) = v * (field->physical ? channel->per_unit : 1.0);
  }
};

const std::vector<Term>& terms() {
  static const std::vector<Term> all = [] {
    std::vector<Term> out;
    for (const SpecChannel& c : kSpecChannels)
      for (const SpecField& f : kSpecFields) {
        const std::string path = fmt::format("{}.{}{}", c.path, f.name, f.physical ? fmt::format("_{}", c.unit) : "");
        out.push_back({{path, f.physical ? c.unit : "", f.floor, false, f.bias}, &c, &f, nullptr});
      }
    for (const PlainTerm& p : kPlainTerms)
      out.push_back({{std::string(p.path), p.unit, p.floor, p.is_switch, p.bias}, nullptr, nullptr, &p});
    return out;
  }();
  return all;
}

const Term* find_term(std::string_view path) {
  const auto& all = terms();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Term& t) { return t.term.path == path; });
  return it == all.end() ? nullptr : &*it;
}

void apply_presets(const NavaidErrors& e, EnvironmentConfig& c) {
  c.mls = e.mls == ErrorPreset::none ? env::MlsErrors{} : env::MlsErrors::reconstructed();
  // The bandwidths and the update interval stay without errors: no error is left to shape.
  const auto without_errors = [](env::TacanErrors& s) {
    s.gbias_deg = s.vakgrd_deg = s.sigc_deg = 0;
    s.dmbias_ft = s.dmeb_ft = 0;
  };
  c.tacan = env::TacanErrors{};
  if (e.tacan == ErrorPreset::none) without_errors(c.tacan);
  c.vor = env::vor_dme_errors();  // vor
  if (e.vor == ErrorPreset::none) without_errors(c.vor);
  c.ils = env::IlsErrors::of_category(e.ils, c.airfield.ils);  // nav-ils
}

// "mls.azimuth.bias_deg" -> table "environment.mls.azimuth", key "bias_deg".
std::pair<std::string, std::string> table_and_key(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  return {"environment." + std::string(path.substr(0, dot)), std::string(path.substr(dot + 1))};
}

std::string number_text(double v) {
  std::string s = fmt::format("{}", v);  // the shortest text that reads back to the same double
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string_view preset_name(ErrorPreset p) { return p == ErrorPreset::none ? "none" : "reconstructed"; }

const std::vector<ErrorTerm>& error_terms() {
  static const std::vector<ErrorTerm> all = [] {
    std::vector<ErrorTerm> out;
    for (const Term& t : terms()) out.push_back(t.term);
    return out;
  }();
  return all;
}

const ErrorTerm* find_error_term(std::string_view path) {
  const Term* t = find_term(path);
  return t ? &t->term : nullptr;
}

double term_value(const NavaidErrors& e, const ErrorTerm& t) {
  if (const auto it = e.terms.find(t.path); it != e.terms.end()) return it->second;
  EnvironmentConfig c;
  apply_presets(e, c);
  return find_term(t.path)->get(c);
}

const std::vector<std::string>& noise_channels() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> out;
    for (const SpecChannel& c : kSpecChannels) out.emplace_back(c.path);
    out.emplace_back("tacan.bearing");
    out.emplace_back("tacan.range");
    return out;
  }();
  return all;
}

void scale_noise(NavaidErrors& e, std::string_view channel, double factor) {
  std::vector<std::string> paths;
  if (channel == "tacan.bearing") {
    paths = {"tacan.sigc_deg"};
  } else if (channel == "tacan.range") {
    paths = {"tacan.dmeb_ft"};
  } else {
    const auto c = std::find_if(kSpecChannels.begin(), kSpecChannels.end(), [&](const SpecChannel& s) { return s.path == channel; });
    if (c == kSpecChannels.end()) throw Error(fmt::format("no error channel {}", channel));
    for (std::string_view f : {"gm_sigma", "white_sigma"}) paths.push_back(fmt::format("{}.{}_{}", c->path, f, c->unit));
  }
  for (const std::string& p : paths) e.terms[p] = term_value(e, *find_error_term(p)) * factor;
}

void apply_errors(const NavaidErrors& e, EnvironmentConfig& c) {
  apply_presets(e, c);
  for (const auto& [path, value] : e.terms) find_term(path)->set(c, value);
  for (const auto& [navaid, w] : e.outages) {  // vor
    const env::NavaidOutage outage{w[0], w[1]};
    if (navaid == "mls") c.outages.mls = outage;
    else if (navaid == "tacan") c.outages.tacan = outage;
    else c.outages.vor = outage;
  }
}

std::string write_errors(const NavaidErrors& e) {
  std::map<std::string, std::vector<std::string>> tables;
  if (e.mls != ErrorPreset::reconstructed) tables["environment.mls"].push_back(fmt::format("errors = \"{}\"", preset_name(e.mls)));
  if (e.tacan != ErrorPreset::reconstructed)
    tables["environment.tacan"].push_back(fmt::format("errors = \"{}\"", preset_name(e.tacan)));
  if (e.vor != ErrorPreset::reconstructed) tables["environment.vor"].push_back(fmt::format("errors = \"{}\"", preset_name(e.vor)));
  for (const auto& [navaid, w] : e.outages)  // vor
    tables["environment." + navaid].push_back(fmt::format("outage_s = [{}, {}]", number_text(w[0]), number_text(w[1])));
  if (e.ils != env::IlsCategory::one)  // nav-ils
    tables["environment.ils"].push_back(fmt::format("category = \"{}\"", env::to_string(e.ils)));
  for (const auto& [path, value] : e.terms) {
    const auto [table, key] = table_and_key(path);
    const bool is_switch = find_term(path)->term.is_switch;
    tables[table].push_back(fmt::format("{} = {}", key, is_switch ? (value != 0 ? "true" : "false") : number_text(value)));
  }
  std::string out;
  for (const auto& [table, lines] : tables) {
    out += fmt::format("\n[{}]\n", table);
    for (const std::string& l : lines) out += l + "\n";
  }
  return out;
}

namespace {

// The keys a table under [environment.NAVAID] may hold: its terms, and its channels' names.
std::string known_keys(std::string_view table) {
  std::string list;
  std::vector<std::string> seen;
  const std::string prefix = std::string(table) + ".";
  for (const Term& t : terms()) {
    if (!t.term.path.starts_with(prefix)) continue;
    std::string key = t.term.path.substr(prefix.size());
    key = key.substr(0, key.find('.'));
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    list += (list.empty() ? "" : ", ") + key;
  }
  return list;
}

void read_term(const toml::node& value, const Term& t, NavaidErrors& e) {
  if (t.term.is_switch) {
    if (!value.is_boolean()) TomlReader::fail(value.source(), fmt::format("{} is a switch: true or false", t.term.path));
    e.terms[t.term.path] = *value.value<bool>() ? 1.0 : 0.0;
    return;
  }
  const auto v = value.value<double>();
  if (!v || !std::isfinite(*v)) TomlReader::fail(value.source(), fmt::format("{} must be a finite number", t.term.path));
  if (*v < t.term.floor)
    TomlReader::fail(value.source(), fmt::format("{} must be {} or more", t.term.path, t.term.floor));
  e.terms[t.term.path] = *v;
}

ErrorPreset read_preset(const toml::node& value, std::string_view navaid) {
  const auto s = value.value<std::string_view>();
  if (s == "none") return ErrorPreset::none;
  if (s == "reconstructed") return ErrorPreset::reconstructed;
  TomlReader::fail(value.source(), fmt::format("{} errors are \"none\" or \"reconstructed\"",
                                   navaid == "mls" ? "MLS" : (navaid == "vor" ? "VOR/DME" : "TACAN")));
}

ErrorPreset& preset_of(NavaidErrors& e, std::string_view navaid) {
  return navaid == "mls" ? e.mls : (navaid == "vor" ? e.vor : e.tacan);
}

// outage_s = [start, end] (vor): seconds of operate, 0 <= start < end.
std::array<double, 2> read_outage(const toml::node& value) {
  const toml::array* a = value.as_array();
  const auto number = [](const toml::node* n) { return n ? n->value<double>() : std::nullopt; };
  const auto start = a && a->size() == 2 ? number(a->get(0)) : std::nullopt;
  const auto end = a && a->size() == 2 ? number(a->get(1)) : std::nullopt;
  if (!start || !end || !std::isfinite(*start) || !std::isfinite(*end) || *start < 0 || *end <= *start)
    TomlReader::fail(value.source(), "outage_s is [start, end], seconds of operate with 0 <= start < end");
  return {*start, *end};
}

void read_table(const toml::table& t, const std::string& path, NavaidErrors& e) {
  for (const auto& [key, value] : t) {
    const std::string sub = path + "." + std::string(key.str());
    const bool navaid = path.find('.') == std::string::npos;
    if (navaid && key.str() == "errors" && path != "sensors") {
      preset_of(e, path) = read_preset(value, path);
    } else if (navaid && key.str() == "outage_s" && path != "sensors") {
      e.outages[path] = read_outage(value);
    } else if (const Term* term = find_term(sub)) {
      read_term(value, *term, e);
    } else if (navaid && !known_keys(sub).empty()) {  // a channel
      if (!value.is_table())
        TomlReader::fail(value.source(), fmt::format("'{}' is a table of {}'s error terms", key.str(), sub));
      read_table(*value.as_table(), sub, e);
    } else {
      const bool station = navaid && path != "sensors";
      TomlReader::fail(key.source(), fmt::format("unknown key '{}' in [environment.{}] (known: {}{}{})", key.str(), path,
                                     station ? "errors, " : "", known_keys(path), station ? ", outage_s" : ""));
    }
  }
}

// [environment.ils]: the facility's category (nav-ils; aircraft/environment/ils.hpp).
void read_ils(const toml::node& n, NavaidErrors& e) {
  if (!n.is_table()) TomlReader::fail(n.source(), "'ils' must be a table");
  for (const auto& [key, value] : *n.as_table()) {
    if (key.str() != "category")
      TomlReader::fail(key.source(), fmt::format("unknown key '{}' in [environment.ils] (known: category)", key.str()));
    const auto text = value.value<std::string_view>();
    if (!text) TomlReader::fail(value.source(), "the ILS category is \"I\", \"II\" or \"III\"");
    try {
      e.ils = env::parse_ils_category(*text);
    } catch (const Error& err) {
      TomlReader::fail(value.source(), err.what());
    }
  }
}

}  // namespace

void read_errors(const toml::table& environment, NavaidErrors& e) {
  if (const toml::node* n = environment.get("ils")) read_ils(*n, e);
  for (std::string_view navaid : kNavaids) {
    const toml::node* n = environment.get(navaid);
    if (!n) continue;
    if (!n->is_table()) TomlReader::fail(n->source(), fmt::format("'{}' must be a table", navaid));
    read_table(*n->as_table(), std::string(navaid), e);
    EnvironmentConfig c;
    apply_errors(e, c);
    try {
      if (navaid == "mls") c.mls.validate();
      else if (navaid == "tacan") c.tacan.validate();
      else if (navaid == "vor") c.vor.validate("VOR/DME");
      else c.sensors.validate();
    } catch (const SourceError&) {
      throw;
    } catch (const Error& err) {
      TomlReader::fail(n->source(), err.what());
    }
  }
}

}  // namespace sharp::harness
