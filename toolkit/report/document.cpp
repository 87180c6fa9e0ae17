#include "report/document.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/error.hpp"

namespace sharp::report {
namespace {

using json = nlohmann::json;

// RFC 6901: '~' and '/' inside a key are escaped.
std::string pointer_token(std::string_view key) {
  std::string token;
  for (char c : key) {
    if (c == '~')
      token += "~0";
    else if (c == '/')
      token += "~1";
    else
      token += c;
  }
  return token;
}

bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    if (length == 0 || i + length > s.size()) return false;
    for (std::size_t k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    i += length;
  }
  return true;
}

// A value of the document and where it is, so that every complaint names its JSON pointer.
class Field {
 public:
  Field(const json& value, std::string pointer) : value_(value), pointer_(std::move(pointer)) {}

  const std::string& pointer() const { return pointer_; }
  bool is_null() const { return value_.is_null(); }

  [[noreturn]] void fail(std::string_view what) const {
    throw Error(fmt::format("invalid report document: {}: {}", pointer_.empty() ? "/" : pointer_, what));
  }

  Field operator[](std::string_view key) const {
    expect(value_.is_object(), "an object");
    const auto it = value_.find(key);
    Field member(it == value_.end() ? value_ : *it, pointer_ + "/" + pointer_token(key));
    if (it == value_.end()) member.fail("missing");
    return member;
  }

  // A member the schema lets a document leave out; nullopt when absent.
  std::optional<Field> optional_member(std::string_view key) const {
    expect(value_.is_object(), "an object");
    const auto it = value_.find(key);
    if (it == value_.end()) return std::nullopt;
    return Field(*it, pointer_ + "/" + pointer_token(key));
  }

  std::string string() const {
    expect(value_.is_string(), "a string");
    const auto& s = value_.get_ref<const std::string&>();
    if (!valid_utf8(s)) fail("not valid UTF-8");
    return s;
  }
  double number() const {
    expect(value_.is_number(), "a number");
    const double x = value_.get<double>();
    if (!std::isfinite(x)) fail("not a finite number");
    return x;
  }
  double positive() const {
    const double x = number();
    if (x <= 0) fail(fmt::format("must be positive, found {}", x));
    return x;
  }
  bool boolean() const {
    expect(value_.is_boolean(), "true or false");
    return value_.get<bool>();
  }
  std::int64_t integer() const {
    expect(value_.is_number_integer(), "an integer");
    if (value_.is_number_unsigned() &&
        value_.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
      fail("integer out of range");
    return value_.get<std::int64_t>();
  }
  std::int64_t count() const {
    const auto n = integer();
    if (n < 0) fail(fmt::format("must not be negative, found {}", n));
    return n;
  }
  std::uint64_t unsigned_integer() const {
    expect(value_.is_number_integer(), "an integer");
    if (!value_.is_number_unsigned() && value_.get<std::int64_t>() < 0) fail("must not be negative");
    return value_.get<std::uint64_t>();
  }

  // Element i of an array known to have it.
  Field at(std::size_t i) const { return Field(value_[i], pointer_ + "/" + std::to_string(i)); }

  // Each element read by `read(Field)`.
  template <class Read>
  auto array(Read read) const {
    expect(value_.is_array(), "an array");
    std::vector<std::invoke_result_t<Read, const Field&>> out;
    out.reserve(value_.size());
    for (std::size_t i = 0; i < value_.size(); ++i) out.push_back(std::invoke(read, at(i)));
    return out;
  }
  // An array of finite numbers (a long time axis: no Field per element unless one is wrong).
  std::vector<double> numbers() const {
    expect(value_.is_array(), "an array");
    std::vector<double> out(value_.size());
    for (std::size_t i = 0; i < value_.size(); ++i) {
      const auto& x = value_[i];
      out[i] = x.is_number() && std::isfinite(x.get<double>()) ? x.get<double>() : at(i).number();
    }
    return out;
  }
  // An array of time-history samples: null (JSON's spelling of a value that is not finite), or a
  // non-finite number, is no value.
  std::vector<std::optional<double>> samples() const {
    expect(value_.is_array(), "an array");
    std::vector<std::optional<double>> out(value_.size());
    for (std::size_t i = 0; i < value_.size(); ++i) {
      const auto& x = value_[i];
      if (x.is_number() && std::isfinite(x.get<double>()))
        out[i] = x.get<double>();
      else if (!x.is_number() && !x.is_null())
        at(i).fail(fmt::format("expected a number or null, found {}", x.type_name()));
    }
    return out;
  }
  // Each member, in key order, read by `read(key, Field)`.
  template <class Read>
  void members(Read read) const {
    expect(value_.is_object(), "an object");
    for (const auto& [key, member] : value_.items())
      read(key, Field(member, pointer_ + "/" + pointer_token(key)));
  }

 private:
  void expect(bool ok, std::string_view what) const {
    if (!ok) fail(fmt::format("expected {}, found {}", what, value_.type_name()));
  }

  const json& value_;
  std::string pointer_;
};

template <class Read>
auto nullable(const Field& f, Read read) -> std::optional<std::invoke_result_t<Read, const Field&>> {
  if (f.is_null()) return std::nullopt;
  return std::invoke(read, f);
}

std::optional<std::string> optional_string(const Field& f) { return nullable(f, &Field::string); }
std::optional<double> optional_number(const Field& f) { return nullable(f, &Field::number); }

// The configurations' names, which every other part of the document refers to.
class ConfigNames {
 public:
  ConfigNames(const std::vector<Config>& configs, const Field& list) {
    for (std::size_t i = 0; i < configs.size(); ++i) {
      if (std::find(names_.begin(), names_.end(), configs[i].name) != names_.end())
        list.fail(fmt::format("configuration \"{}\" appears twice", configs[i].name));
      names_.push_back(configs[i].name);
    }
  }
  std::size_t index(const std::string& name, const Field& where) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end())
      where.fail(fmt::format("\"{}\" is not one of the configurations ({})", name, fmt::join(names_, ", ")));
    return std::size_t(it - names_.begin());
  }
  // A string field that names a configuration.
  std::string read(const Field& f) const {
    auto name = f.string();
    index(name, f);
    return name;
  }

 private:
  std::vector<std::string> names_;
};

Scenario read_scenario(const Field& f) {
  Scenario s;
  s.name = f["name"].string();
  s.file = optional_string(f["file"]);
  s.mode = f["mode"].string();
  if (s.mode != "independent" && s.mode != "lockstep" && s.mode != "both")
    f["mode"].fail(fmt::format("expected \"independent\", \"lockstep\" or \"both\", found \"{}\"", s.mode));
  s.duration_s = f["duration_s"].number();
  s.frame_s = f["frame_s"].positive();
  s.frames = f["frames"].count();
  s.seed = f["seed"].unsigned_integer();
  s.description = optional_string(f["description"]);
  return s;
}

void read_contact_point(const Field& f, ContactPoint& p) {
  p.time_s = f["time_s"].number();
  p.x_ft = f["x_ft"].number();
  p.y_ft = f["y_ft"].number();
  p.sink_rate_fps = f["sink_rate_fps"].number();
}

FirstContact read_first_contact(const Field& f) {
  FirstContact c;
  c.gear = f["gear"].string();
  if (c.gear != "nose" && c.gear != "main")
    f["gear"].fail(fmt::format("expected \"nose\" or \"main\", found \"{}\"", c.gear));
  read_contact_point(f, c);
  c.theta_deg = f["theta_deg"].number();
  return c;
}

Touchdown read_touchdown(const Field& f) {
  Touchdown t;
  read_contact_point(f, t);
  if (const auto theta = f.optional_member("theta_deg")) t.theta_deg = theta->number();
  if (const auto first = f.optional_member("first_contact"); first && !first->is_null())
    t.first_contact = read_first_contact(*first);
  return t;
}

Config read_config(const Field& f) {
  Config c;
  c.name = f["name"].string();
  f["forms"].members([&](const std::string& routine, const Field& form) {
    c.forms.push_back({routine, form.string()});
  });
  if (const auto frames = f.optional_member("frames")) c.frames = frames->count();
  if (const auto stop = f.optional_member("stop")) c.stop = optional_string(*stop);
  if (const auto touchdown = f.optional_member("touchdown"); touchdown && !touchdown->is_null())
    c.touchdown = read_touchdown(*touchdown);
  return c;
}

CellDivergence read_cell_divergence(const Field& f, const ConfigNames& names) {
  CellDivergence d;
  d.a = names.read(f["a"]);
  d.b = names.read(f["b"]);
  d.kind = f["kind"].string();
  d.name = f["name"].string();
  d.cell = nullable(f["cell"], &Field::count);
  d.unit = f["unit"].string();
  d.lsb = f["lsb"].positive();
  d.max_abs = f["max_abs"].number();
  d.max_lsb = f["max_lsb"].number();
  d.rms = f["rms"].number();
  d.rms_lsb = f["rms_lsb"].number();
  d.time_of_max_s = optional_number(f["time_of_max_s"]);
  d.first_beyond_s = optional_number(f["first_beyond_s"]);
  d.tolerance_lsb = f["tolerance_lsb"].number();
  d.pass = f["pass"].boolean();
  d.exception = optional_string(f["exception"]);
  return d;
}

TrajectoryDivergence read_trajectory_divergence(const Field& f, const ConfigNames& names) {
  TrajectoryDivergence d;
  d.a = names.read(f["a"]);
  d.b = names.read(f["b"]);
  d.name = f["name"].string();
  d.unit = f["unit"].string();
  d.max_abs = f["max_abs"].number();
  d.rms = f["rms"].number();
  d.time_of_max_s = optional_number(f["time_of_max_s"]);
  d.tolerance = f["tolerance"].number();
  d.first_beyond_s = optional_number(f["first_beyond_s"]);
  d.pass = f["pass"].boolean();
  return d;
}

Overflow read_overflow(const Field& f, const ConfigNames& names) {
  Overflow o;
  o.config = names.read(f["config"]);
  o.run = f["run"].string();
  if (o.run != "independent" && o.run != "lockstep") f["run"].fail("run is \"independent\" or \"lockstep\"");
  o.source = f["source"].string();
  o.routine = optional_string(f["routine"]);
  o.cell = optional_string(f["cell"]);
  o.where = optional_string(f["where"]);
  o.first_time_s = f["first_time_s"].number();
  o.count = f["count"].count();
  o.operation = f["operation"].string();
  o.description = f["description"].string();
  o.explained = optional_string(f["explained"]);
  return o;
}

CoreBank read_bank(const Field& f) {
  const auto common = f.optional_member("common");
  return {f["bank"].count(),
          f["code"].count(),
          f["constant"].count(),
          f["data"].count(),
          common ? common->count() : 0,
          f["used"].count()};
}

CoreRoutine read_core_routine(const Field& f, const std::vector<CoreBank>& banks) {
  CoreRoutine r{f["name"].string(),    f["bank"].count(), f["entry"].string(), f["code"].count(),
                f["constant"].count(), f["data"].count(), f["words"].count()};
  if (std::none_of(banks.begin(), banks.end(), [&](const CoreBank& b) { return b.bank == r.bank; }))
    f["bank"].fail(fmt::format("bank {} is not listed in /core/banks", r.bank));
  return r;
}

Core read_core(const Field& f) {
  Core c;
  c.bank_words = f["bank_words"].count();
  if (c.bank_words == 0) f["bank_words"].fail("must be positive");
  c.banks = f["banks"].array(read_bank);
  c.routines = f["routines"].array([&](const Field& r) { return read_core_routine(r, c.banks); });
  return c;
}

void read_timing(const Field& f, Timing& t) {
  t.min_us = f["min_us"].number();
  t.mean_us = f["mean_us"].number();
  t.max_us = f["max_us"].number();
}

RoutineTiming read_routine_timing(const Field& f) {
  RoutineTiming t;
  t.name = f["name"].string();
  t.calls = f["calls"].count();
  read_timing(f, t);
  return t;
}

ConfigCycles read_config_cycles(const Field& f, const ConfigNames& names) {
  ConfigCycles c;
  c.config = names.read(f["config"]);
  c.measured = f["measured"].boolean();
  const Field frame = f["frame"];
  read_timing(frame, c.frame);
  c.frame.worst_frame = frame["worst_frame"].count();
  c.frame.worst_time_s = frame["worst_time_s"].number();
  c.routines = f["routines"].array(read_routine_timing);
  return c;
}

Cycles read_cycles(const Field& f, const ConfigNames& names) {
  Cycles c;
  c.frame_budget_us = f["frame_budget_us"].positive();
  c.configs = f["configs"].array([&](const Field& x) { return read_config_cycles(x, names); });
  return c;
}

Variable read_variable(const Field& f, const ConfigNames& names, std::size_t samples) {
  Variable v;
  v.name = f["name"].string();
  v.unit = f["unit"].string();
  f["series"].members([&](const std::string& config, const Field& series) {
    Series s{names.index(config, series), series.samples()};
    if (s.values.size() != samples)
      series.fail(fmt::format("{} values for {} times in /trajectories/time_s", s.values.size(), samples));
    v.series.push_back(std::move(s));
  });
  std::sort(v.series.begin(), v.series.end(),
            [](const Series& x, const Series& y) { return x.config < y.config; });
  return v;
}

Trajectories read_trajectories(const Field& f, const ConfigNames& names) {
  Trajectories t;
  const Field time = f["time_s"];
  t.time_s = time.numbers();
  for (std::size_t i = 1; i < t.time_s.size(); ++i)
    if (t.time_s[i] < t.time_s[i - 1])
      time.at(i).fail(fmt::format("time goes backwards ({} after {})", t.time_s[i], t.time_s[i - 1]));
  t.variables =
      f["variables"].array([&](const Field& v) { return read_variable(v, names, t.time_s.size()); });
  return t;
}

NavigationAxisError read_navigation_axis(const Field& f) {
  NavigationAxisError a;
  a.name = f["name"].string();
  a.cell = f["cell"].string();
  a.truth = f["truth"].string();
  a.unit = f["unit"].string();
  a.mean = optional_number(f["mean"]);
  a.sigma = optional_number(f["sigma"]);
  a.max_abs = optional_number(f["max_abs"]);
  a.time_of_max_s = optional_number(f["time_of_max_s"]);
  return a;
}

NavaidSwitch read_navaid_switch(const Field& f) {
  return {f["time_s"].number(),  f["from"].number(),          f["to"].number(),
          f["window_s"].number(), f["step_ft"].number(),      f["moved_ft"].number(),
          f["largest_step_ft"].number(), f["settled_after_s"].number()};
}

NavigationError read_navigation(const Field& f, const ConfigNames& names) {
  NavigationError n;
  n.from_s = f["from_s"].number();
  n.configs = f["configs"].array([&](const Field& c) {
    ConfigNavigationError e{names.read(c["config"]), c["frames"].count(), c["axes"].array(read_navigation_axis), {}};
    if (const auto switches = c.optional_member("switches"))  // optional member: older documents
      e.switches = switches->array(read_navaid_switch);
    return e;
  });
  return n;
}

Verdict read_verdict(const Field& f) { return {f["pass"].boolean(), f["failures"].array(&Field::string)}; }

}  // namespace

Document read_document(const json& doc) {
  const Field root(doc, "");
  Document d;
  d.tool = root["tool"].string();
  d.version = root["version"].string();
  d.scenario = read_scenario(root["scenario"]);
  d.configs = root["configs"].array(read_config);
  const ConfigNames names(d.configs, root["configs"]);
  if (const auto flying = root["scenario"].optional_member("flying"))
    d.scenario.flying = nullable(*flying, [&](const Field& f) { return names.read(f); });
  const auto with_names = [&](auto read) {
    return [&names, read](const Field& f) { return read(f, names); };
  };
  d.divergence = root["divergence"].array(with_names(read_cell_divergence));
  d.trajectory_divergence = root["trajectory_divergence"].array(with_names(read_trajectory_divergence));
  d.overflows = root["overflows"].array(with_names(read_overflow));
  d.core = nullable(root["core"], read_core);
  d.cycles = read_cycles(root["cycles"], names);
  d.trajectories = read_trajectories(root["trajectories"], names);
  if (const auto navigation = root.optional_member("navigation_error"))  // optional member: older documents
    d.navigation = nullable(*navigation, [&](const Field& f) { return read_navigation(f, names); });
  d.verdict = read_verdict(root["verdict"]);
  return d;
}

}  // namespace sharp::report
