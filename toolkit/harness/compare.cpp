#include "harness/compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "aircraft/units.hpp"
#include "common/common_block.hpp"
#include "harness/cells.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

using nlohmann::json;

json number_or_null(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

bool uses_float(const Avionics& a) { return a.uses(Form::floating); }

// What two histories of one quantity differ by.
struct Difference {
  double max_abs = 0, rms = 0;
  double of_bound = 0;  // the largest difference over the frame's bound (1: at it), where the bound is not 0
  std::size_t max_frame = 0;
  std::optional<std::size_t> first_beyond;
};

// `bound_at(k)`: the tolerance at frame k.
template <class Bound, class At>
Difference difference(std::size_t frames, Bound bound_at, At diff_at) {
  Difference d;
  double sum = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const double e = diff_at(k);
    const double m = std::fabs(e);
    if (m > d.max_abs) {
      d.max_abs = m;
      d.max_frame = k;
    }
    sum += e * e;
    const double bound = bound_at(k);
    if (bound > 0) d.of_bound = std::max(d.of_bound, m / bound);
    if (!d.first_beyond && m > bound) d.first_beyond = k;
  }
  d.rms = frames ? std::sqrt(sum / static_cast<double>(frames)) : 0;
  return d;
}

std::optional<double> time_of(const RunResult& r, std::optional<std::size_t> frame) {
  if (!frame) return std::nullopt;
  return static_cast<double>(*frame) * r.frame_s;
}

// The documented exception that explains a difference of `cell` at `frame`, if one does.
const Exception* explaining(const RunResult& r, const ConfigRun& a, std::size_t frame, int cell) {
  const common::CommonBlock& block = *r.program->block;
  std::vector<word::Word> after(block.size());
  const std::size_t n = r.cells.size();
  for (std::size_t i = 0; i < n; ++i)
    after[static_cast<std::size_t>(r.cells[i]) - 1] = word::Word::from_bits(a.bits[frame * n + i]);
  for (const RoutineSpec& routine : r.program->routines)
    for (const Exception& e : routine.exceptions)
      if (find_cell(block, e.cell) == cell && e.applies && e.applies(after)) return &e;
  return nullptr;
}

// The discrete's two histories differ at frame k only in when they change: each form's value at k is
// one the other holds within `window` frames of k.
bool shifted_at(const ConfigRun& a, const ConfigRun& b, std::size_t column, std::size_t columns, std::size_t frames,
                std::size_t k, std::size_t window) {
  const double va = a.at(k, column, columns), vb = b.at(k, column, columns);
  if (va == vb) return false;
  const std::size_t from = k > window ? k - window : 0, to = std::min(frames, k + window + 1);
  const auto holds = [&](const ConfigRun& c, double v) {
    for (std::size_t j = from; j < to; ++j)
      if (c.at(j, column, columns) == v) return true;
    return false;
  };
  return holds(b, va) && holds(a, vb);
}

// Whether every frame where `beyond` holds lies within the declared window after a shifted change of
// one of the tolerance's discretes (Tolerance::transitions).
template <class Beyond>
bool within_transition(const RunResult& r, const ConfigRun& a, const ConfigRun& b, const Tolerance& t, std::size_t frames,
                       Beyond beyond) {
  std::vector<std::size_t> columns;
  for (std::string_view name : t.transitions) {
    const std::optional<int> cell = find_cell(*r.program->block, name);
    const auto it = cell ? std::find(r.cells.begin(), r.cells.end(), *cell) : r.cells.end();
    if (it != r.cells.end()) columns.push_back(static_cast<std::size_t>(it - r.cells.begin()));
  }
  if (columns.empty() || t.transition_frames <= 0) return false;
  const auto window = static_cast<std::size_t>(t.transition_frames);
  std::optional<std::size_t> last;
  for (std::size_t k = 0; k < frames; ++k) {
    for (std::size_t column : columns)
      if (shifted_at(a, b, column, r.cells.size(), frames, k, window)) last = k;
    if (beyond(k) && (!last || k - *last > window)) return false;
  }
  return true;
}

std::string_view why_of(const Tolerance& t) { return t.loop_lsb > t.lsb ? t.loop_why : t.why; }

// Two runs' values of column i at frame k, a - b; an angle in degrees the short way round: a heading
// of 359.9 against 0.1 (IPSIA is 0..360) is 0.2 deg apart, and no two forms' angles differ by half a
// turn within any tolerance.
double cell_difference(const ConfigRun& a, const ConfigRun& b, const common::CellSpec* spec, std::size_t i,
                       std::size_t columns, std::size_t k) {
  const double e = a.at(k, i, columns) - b.at(k, i, columns);
  return spec && spec->unit == "deg" ? std::remainder(e, 360.0) : e;
}

// The columns of a cell a declaration names: each element NAME(i) of an array, or the cell (by its
// name, an alias or ARRAY(i)).
std::vector<std::size_t> columns_of(const RunResult& r, std::string_view name) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < r.cell_names.size(); ++i) {
    const std::string_view n = r.cell_names[i];
    if (n.size() > name.size() && n.starts_with(name) && n[name.size()] == '(') out.push_back(i);
  }
  if (!out.empty()) return out;
  const std::optional<int> cell = find_cell(*r.program->block, name);
  const auto it = cell ? std::find(r.cells.begin(), r.cells.end(), *cell) : r.cells.end();
  if (it != r.cells.end()) out.push_back(static_cast<std::size_t>(it - r.cells.begin()));
  return out;
}

// What a declared tolerance's carried inputs add to the cell's bound at each frame (physical units):
// each input's gain times its largest difference between the two runs there (Tolerance::carried).
std::vector<double> carried_bounds(const RunResult& r, const ConfigRun& a, const ConfigRun& b, const Tolerance* t,
                                   std::size_t frames) {
  if (!t || t->carried.empty()) return {};
  std::vector<double> out(frames, 0.0);
  const std::size_t n = r.cells.size();
  for (const CarriedInput& input : t->carried) {
    const std::vector<std::size_t> columns = columns_of(r, input.cell);
    const std::vector<std::size_t> times = input.times.empty() ? std::vector<std::size_t>{} : columns_of(r, input.times);
    if (columns.empty() || (!input.times.empty() && times.size() != 1))
      throw Error(fmt::format("{}'s tolerance carries {} (times {}), which the comparison does not record", t->cell,
                              input.cell, input.times.empty() ? "1" : input.times));
    for (std::size_t k = 0; k < frames; ++k) {
      double largest = 0;
      for (std::size_t j : columns)
        largest = std::max(largest, std::fabs(cell_difference(a, b, r.program->block->covering(r.cells[j]), j, n, k)));
      out[k] += input.gain * (times.empty() ? 1.0 : std::fabs(a.at(k, times.front(), n))) * largest;
    }
  }
  return out;
}

// The declaration that judges a cell at each frame: of those the program makes for it, the first in
// its order whose writer's mode (Tolerance::writer_mode) holds in the first run at that frame, else
// the first that names no mode (the cell's one bound when no declaration names a mode).
std::vector<const Tolerance*> judging(const RunResult& r, const ConfigRun& a, int cell, std::size_t frames) {
  const std::vector<const Tolerance*> all = r.program->tolerances(cell);
  const auto fallback = std::find_if(all.begin(), all.end(), [](const Tolerance* t) { return t->writer_mode.empty(); });
  std::vector<const Tolerance*> out(frames, fallback == all.end() ? nullptr : *fallback);
  for (auto it = all.rbegin(); it != all.rend(); ++it) {  // the first in order wins: it is set last
    const Tolerance& t = **it;
    if (t.writer_mode.empty()) continue;
    const std::vector<std::size_t> mode = columns_of(r, t.writer_mode);
    if (mode.size() != 1) throw Error(fmt::format("{}'s tolerance names the mode {}, which the comparison does not record", t.cell, t.writer_mode));
    for (std::size_t k = 0; k < frames; ++k) {
      const double v = a.at(k, mode.front(), r.cells.size());
      if (std::find(t.writer_modes.begin(), t.writer_modes.end(), v) != t.writer_modes.end()) out[k] = &t;
    }
  }
  return out;
}

// The reason the declarations give for a cell's frames beyond their bounds, when the declaration
// judging each of them gives it: the open loop in lockstep (Tolerance::open_in_lockstep), else a
// decision the forms take a few frames apart (Tolerance::transitions); empty when a frame is left
// unexplained.
template <class Beyond>
std::string_view declared_reason(const RunResult& r, const ConfigRun& a, const ConfigRun& b,
                                 const std::vector<const Tolerance*>& declared, std::size_t first_beyond,
                                 bool lockstep, Beyond beyond) {
  const Tolerance* first = declared[first_beyond];
  if (!first) return {};
  const std::size_t frames = declared.size();
  bool all_open = lockstep, all_shifted = true;
  std::vector<const Tolerance*> checked;
  for (std::size_t k = first_beyond; k < frames; ++k) {
    if (!beyond(k)) continue;
    const Tolerance* t = declared[k];
    all_open = all_open && t && !t->open_in_lockstep.empty();
    if (all_shifted && std::find(checked.begin(), checked.end(), t) == checked.end()) {
      checked.push_back(t);
      all_shifted = t && !t->transitions.empty() &&
                    within_transition(r, a, b, *t, frames, [&](std::size_t j) { return declared[j] == t && beyond(j); });
    }
  }
  return all_open ? first->open_in_lockstep : all_shifted ? first->transition_why : std::string_view{};
}

json cell_divergence(const RunResult& r, std::size_t ia, std::size_t ib, json& failures) {
  const ConfigRun& a = r.compared_cells()[ia];
  const ConfigRun& b = r.compared_cells()[ib];
  const bool exact = !uses_float(*a.avionics) && !uses_float(*b.avionics);
  const std::size_t frames = std::min(a.frames, b.frames);
  const std::size_t n = r.cells.size();
  const common::CommonBlock& block = *r.program->block;
  const Tolerances& tol = r.scenario->tolerances;
  const bool lockstep = !r.lockstep.empty() || r.scenario->mode == CompareMode::lockstep;
  json out = json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const common::CellSpec* spec = block.covering(r.cells[i]);
    const double lsb = spec ? spec->lsb() : 1.0;
    const auto named = tol.cells.find(r.cell_names[i]);
    const bool scenario_bound = exact || named != tol.cells.end();
    // The routines' declarations judge unless the scenario names the cell or no float form is involved.
    const std::vector<const Tolerance*> declared =
        scenario_bound ? std::vector<const Tolerance*>(frames, nullptr) : judging(r, a, r.cells[i], frames);
    const auto static_lsb = [&](const Tolerance* t) {
      return exact ? 0.0 : named != tol.cells.end() ? named->second : t ? std::max({t->lsb, t->loop_lsb, tol.lsb}) : tol.lsb;
    };
    std::map<const Tolerance*, std::vector<double>> carried;
    for (const Tolerance* t : declared)
      if (t && !carried.count(t)) carried[t] = carried_bounds(r, a, b, t, frames);
    const auto carried_at = [&](std::size_t k) {
      const std::vector<double>& c = carried[declared[k]];
      return c.empty() ? 0.0 : c[k];
    };
    const auto bound_at = [&](std::size_t k) { return static_lsb(declared[k]) * lsb + (declared[k] ? carried_at(k) : 0.0); };
    const auto signed_difference = [&](std::size_t k) { return cell_difference(a, b, spec, i, n, k); };
    const auto beyond = [&](std::size_t k) { return std::fabs(signed_difference(k)) > bound_at(k); };
    Difference d = difference(frames, bound_at, signed_difference);
    if (exact && !d.first_beyond) {  // the same value in another pattern (-0 and +0) is a divergence too
      for (std::size_t k = 0; k < frames && !d.first_beyond; ++k)
        if (a.bits[k * n + i] != b.bits[k * n + i]) d.first_beyond = k;
    }
    const Exception* why = d.first_beyond ? explaining(r, a, *d.first_beyond, r.cells[i]) : nullptr;
    const std::string_view reason =
        d.first_beyond && !why ? declared_reason(r, a, b, declared, *d.first_beyond, lockstep, beyond) : std::string_view{};
    const bool pass = !d.first_beyond || why || !reason.empty();
    if (!pass)
      failures.push_back(fmt::format("{} differs between {} and {} by {:.6g} {} ({:.3g} LSB) at {:.2f} s",
                                     r.cell_names[i], a.name, b.name, d.max_abs, spec ? spec->unit : "",
                                     d.max_abs / lsb, static_cast<double>(d.max_frame) * r.frame_s));
    // The bound shown is the one judging the frame of the largest difference.
    const Tolerance* shown = frames ? declared[d.max_frame] : nullptr;
    const bool shown_carries = shown && !carried[shown].empty();
    out.push_back({{"a", a.name},
                   {"b", b.name},
                   {"kind", "cell"},
                   {"name", r.cell_names[i]},
                   {"cell", r.cells[i]},
                   {"unit", spec ? std::string(spec->unit) : std::string("counts")},
                   {"lsb", lsb},
                   {"max_abs", d.max_abs},
                   {"max_lsb", d.max_abs / lsb},
                   {"rms", d.rms},
                   {"rms_lsb", d.rms / lsb},
                   {"time_of_max_s", static_cast<double>(d.max_frame) * r.frame_s},
                   {"first_beyond_s", number_or_null(time_of(r, d.first_beyond))},
                   {"tolerance_lsb", static_lsb(shown)},
                   {"tolerance_why", shown ? json(std::string(why_of(*shown))) : json(nullptr)},
                   {"tolerance_carried", shown_carries ? json(std::string(shown->carried_why)) : json(nullptr)},
                   {"of_bound", d.of_bound},
                   {"pass", pass},
                   {"exception", why ? json(std::string(why->why)) : !reason.empty() ? json(std::string(reason)) : json(nullptr)}});
  }
  return out;
}

// The frames a flight spends in the air: up to its first wheel contact (any strut's, the nose wheel's
// often seconds before the mains'), or all of them.
std::size_t airborne_frames(const RunResult& r, const ConfigRun& c) {
  if (!c.first_contact.occurred) return c.frames;
  return std::min(c.frames, static_cast<std::size_t>(std::max(0.0, std::ceil(c.first_contact.time_s / r.frame_s))));
}

// Between forms with float the trajectories are judged in the air, up to the first wheel contact of
// either flight: from there one aircraft meets the runway a frame or more before the other (the impact's
// pitch rate and the elevator's answer to it, then the roll-out's heading and position), which the
// touchdowns' comparison judges. Between forms without float, the whole run to the bit.
json trajectory_divergence(const RunResult& r, std::size_t ia, std::size_t ib, json& failures) {
  const ConfigRun& a = r.configs[ia];
  const ConfigRun& b = r.configs[ib];
  const bool exact = !uses_float(*a.avionics) && !uses_float(*b.avionics);
  const std::size_t frames =
      exact ? std::min(a.frames, b.frames) : std::min({a.frames, b.frames, airborne_frames(r, a), airborne_frames(r, b)});
  const std::size_t n = kTrajectory.size();
  json out = json::array();
  for (std::size_t v = 0; v < n; ++v) {
    const TrajectoryVariable& var = kTrajectory[v];
    const auto named = r.scenario->tolerances.trajectory.find(var.name);
    const double tol = exact ? 0.0 : (named != r.scenario->tolerances.trajectory.end() ? named->second : var.tolerance);
    const Difference d = difference(frames, [&](std::size_t) { return tol; }, [&](std::size_t k) {
      return a.trajectory[k * n + v] - b.trajectory[k * n + v];
    });
    const bool pass = !d.first_beyond;
    if (!pass)
      failures.push_back(fmt::format("trajectory {} differs between {} and {} by {:.4g} {} at {:.2f} s", var.name,
                                     a.name, b.name, d.max_abs, var.unit, static_cast<double>(d.max_frame) * r.frame_s));
    out.push_back({{"a", a.name},
                   {"b", b.name},
                   {"name", var.name},
                   {"unit", var.unit},
                   {"max_abs", d.max_abs},
                   {"rms", d.rms},
                   {"time_of_max_s", static_cast<double>(d.max_frame) * r.frame_s},
                   {"tolerance", tol},
                   {"judged_until_s", static_cast<double>(frames) * r.frame_s},
                   {"first_beyond_s", number_or_null(time_of(r, d.first_beyond))},
                   {"pass", pass}});
  }
  return out;
}

// Two configurations' touchdowns, each quantity against the scenario's [tolerance] touchdown (zero
// between forms without float, where the flights are the same to the bit); a float pair without a
// touchdown tolerance is shown and not judged.
json touchdown_divergence(const RunResult& r, std::size_t ia, std::size_t ib, json& failures) {
  const ConfigRun& a = r.configs[ia];
  const ConfigRun& b = r.configs[ib];
  const bool exact = !uses_float(*a.avionics) && !uses_float(*b.avionics);
  const std::optional<TouchdownTolerance> bound = exact ? TouchdownTolerance{} : r.scenario->tolerances.touchdown;
  const aircraft::TouchdownRecord &ta = a.touchdown, &tb = b.touchdown;
  json out = {{"a", a.name}, {"b", b.name}, {"judged", bound.has_value()}};
  if (ta.occurred != tb.occurred) {
    out["pass"] = !bound;
    if (bound)
      failures.push_back(fmt::format("touchdown: {} {} and {} {}", a.name, ta.occurred ? "touched down" : "did not touch down",
                                     b.name, tb.occurred ? "did" : "did not"));
    return out;
  }
  bool pass = true;
  json quantities = json::array();
  const auto judge = [&](std::string_view name, std::string_view unit, double va, double vb, double TouchdownTolerance::*limit) {
    const double d = std::fabs(va - vb);
    const bool ok = !bound || d <= (*bound).*limit;
    if (!ok)
      failures.push_back(fmt::format("touchdown {} differs between {} and {} by {:.4g} {} (tolerance {:.4g})", name, a.name,
                                     b.name, d, unit, (*bound).*limit));
    pass = pass && ok;
    quantities.push_back({{"name", name}, {"unit", unit}, {"a", va}, {"b", vb}, {"difference", d},
                          {"tolerance", bound ? json((*bound).*limit) : json(nullptr)}, {"pass", ok}});
  };
  if (ta.occurred) {
    judge("x", "ft", ta.x_ft, tb.x_ft, &TouchdownTolerance::x_ft);
    judge("y", "ft", ta.y_ft, tb.y_ft, &TouchdownTolerance::y_ft);
    judge("sink_rate", "ft/s", ta.sink_rate_fps, tb.sink_rate_fps, &TouchdownTolerance::sink_fps);
    judge("time", "s", ta.time_s, tb.time_s, &TouchdownTolerance::time_s);
  }
  out["quantities"] = quantities;
  out["pass"] = pass;
  return out;
}

void add_overflows(const RunResult& r, const std::vector<ConfigRun>& set, std::string_view run, json& out,
                   json& failures) {
  const double ic = static_cast<double>(r.scenario->ic_frames);
  for (const ConfigRun& c : set) {
    const std::string& config = c.name;
    using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;
    struct Group {
      std::uint64_t count = 0;
      std::uint64_t first = 0;
      std::string description;
    };
    std::map<Key, Group> groups;
    for (const OverflowRecord& o : c.avionics->overflows()) {
      Group& g = groups[{o.source, o.routine, o.cell, o.where, o.operation}];
      if (g.count++ == 0 || o.frame < g.first) {
        g.first = o.frame;
        g.description = o.description;
      }
    }
    for (const auto& [key, g] : groups) {
      const auto& [source, routine, cell, where, operation] = key;
      out.push_back({{"config", config},
                     {"run", run},
                     {"source", source},
                     {"routine", routine},
                     {"cell", cell},
                     {"where", where},
                     {"first_time_s", (static_cast<double>(g.first) - ic) * r.frame_s},
                     {"count", g.count},
                     {"operation", operation},
                     {"description", g.description},
                     {"explained", nullptr}});
    }
    if (const std::uint64_t n = c.avionics->overflow_count())
      failures.push_back(fmt::format("{} ({}): {} unexplained overflow{}", config, run, n, n == 1 ? "" : "s"));
  }
}

json overflows(const RunResult& r, json& failures) {
  json out = json::array();
  // The configurations' own runs; in mode both, the lockstep set too.
  const bool lockstep = r.scenario->mode == CompareMode::lockstep;
  add_overflows(r, r.configs, lockstep ? "lockstep" : "independent", out, failures);
  add_overflows(r, r.lockstep, "lockstep", out, failures);
  return out;
}

json core(const RunResult& r, const EmulatedProgram& e) {
  const std::uint32_t bank_words = e.machine.bank_words;
  std::map<std::uint32_t, image::WordCounts> banks;
  for (const auto& [address, w] : e.image.words) (void)w, banks[address / bank_words];
  for (auto& [bank, counts] : banks) counts = e.image.count_words(bank * bank_words, bank * bank_words + bank_words - 1);
  std::map<std::uint32_t, std::uint32_t> common_words;
  for (const common::CellSpec& s : r.program->block->cells())
    common_words[s.address / bank_words] += static_cast<std::uint32_t>(s.count);
  json bank_list = json::array();
  std::map<std::uint32_t, bool> all_banks;
  for (const auto& [b, _] : banks) all_banks[b] = true;
  for (const auto& [b, _] : common_words) all_banks[b] = true;
  for (const auto& [b, _] : all_banks) {
    const image::WordCounts c = banks.count(b) ? banks.at(b) : image::WordCounts{};
    const std::uint32_t stl = common_words.count(b) ? common_words.at(b) : 0;
    bank_list.push_back({{"bank", b},
                         {"code", c.code},
                         {"constant", c.constant},
                         {"data", c.data},
                         {"common", stl},
                         {"used", c.total() + stl}});
  }
  json routines = json::array();
  for (const image::Routine& rt : e.image.routines)
    routines.push_back({{"name", rt.name},
                        {"bank", rt.entry / bank_words},
                        {"entry", fmt::format("{:06o}", rt.entry)},
                        {"code", rt.code_words},
                        {"constant", rt.constant_words},
                        {"data", rt.data_words},
                        {"words", rt.code_words + rt.constant_words + rt.data_words}});
  return {{"bank_words", bank_words}, {"banks", bank_list}, {"routines", routines}};
}

json time_stats(const TimeStats& t) {
  return {{"min_us", t.calls ? t.min_us : 0.0}, {"mean_us", t.mean_us()}, {"max_us", t.max_us}};
}

json cycles(const RunResult& r, json& failures) {
  json configs = json::array();
  for (const ConfigRun& c : r.configs) {
    const Avionics& a = *c.avionics;
    if (!a.has_times()) continue;
    json frame = time_stats(a.frame_time());
    // The frame counts the I.C. frames too; its time is from the start of operate (negative in I.C.).
    frame["worst_frame"] = a.frame_time().worst_frame;
    frame["worst_time_s"] = (static_cast<double>(a.frame_time().worst_frame) - r.scenario->ic_frames) * r.frame_s;
    json routines = json::array();
    for (const auto& [name, t] : a.routine_times()) {
      json j = time_stats(t);
      j["name"] = name;
      j["calls"] = t.calls;
      routines.push_back(j);
    }
    if (a.frame_time().max_us > emu::kFrameMicros)
      failures.push_back(fmt::format("{}: a frame took {:.0f} us, beyond the {:.0f} us frame", c.name,
                                     a.frame_time().max_us, emu::kFrameMicros));
    configs.push_back({{"config", c.name}, {"measured", a.frame_time_measured()}, {"frame", frame}, {"routines", routines}});
  }
  return {{"frame_budget_us", emu::kFrameMicros}, {"configs", configs}};
}

json trajectories(const RunResult& r) {
  std::size_t frames = 0;
  for (const ConfigRun& c : r.configs) frames = std::max(frames, c.frames);
  json time = json::array();
  for (std::size_t k = 0; k < frames; ++k) time.push_back(static_cast<double>(k) * r.frame_s);
  json variables = json::array();
  const std::size_t n = kTrajectory.size();
  for (std::size_t v = 0; v < n; ++v) {
    json series = json::object();
    for (const ConfigRun& c : r.configs) {
      json s = json::array();
      for (std::size_t k = 0; k < c.frames; ++k) s.push_back(c.trajectory[k * n + v]);
      // A flight that stopped earlier (at its touchdown cut-off, a frame before another form's) has gaps.
      for (std::size_t k = c.frames; k < frames; ++k) s.push_back(nullptr);
      series[c.name] = s;
    }
    variables.push_back({{"name", kTrajectory[v].name}, {"unit", kTrajectory[v].unit}, {"series", series}});
  }
  return {{"time_s", time}, {"variables", variables}};
}

// The navigation estimate COMFIL keeps (IXNAV IYNAV IHNAV) against the truth it estimates: the
// aircraft's recorded runway x, y and height.
struct NavigationAxis {
  std::string_view name, cell, truth;
};
constexpr std::array<NavigationAxis, 3> kNavigationAxes{{
    {"along-track", "IXNAV", "x"}, {"cross-track", "IYNAV", "y"}, {"height", "IHNAV", "height"}}};

std::optional<std::size_t> column_of(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

std::size_t trajectory_column(std::string_view name) {
  const auto it = std::find_if(kTrajectory.begin(), kTrajectory.end(),
                               [&](const TrajectoryVariable& v) { return v.name == name; });
  return static_cast<std::size_t>(it - kTrajectory.begin());
}

// Mean, sigma (about the mean) and max |error| of one axis over the frames from `first` on.
json axis_error(const RunResult& r, const ConfigRun& c, const NavigationAxis& axis, std::size_t cell,
                std::size_t first) {
  const std::size_t n = r.cells.size();
  const std::size_t v = trajectory_column(axis.truth);
  double sum = 0, sum_sq = 0, max_abs = 0;
  std::size_t max_frame = first;
  for (std::size_t k = first; k < c.frames; ++k) {
    const double e = c.at(k, cell, n) - c.trajectory[k * kTrajectory.size() + v];
    sum += e;
    sum_sq += e * e;
    if (std::fabs(e) > max_abs) max_abs = std::fabs(e), max_frame = k;
  }
  const std::size_t count = c.frames > first ? c.frames - first : 0;
  const auto stat = [&](double value) { return count ? json(value) : json(nullptr); };
  const double mean = count ? sum / static_cast<double>(count) : 0;
  const double variance = count ? std::max(0.0, sum_sq / static_cast<double>(count) - mean * mean) : 0;
  return {{"name", axis.name},
          {"cell", axis.cell},
          {"truth", axis.truth},
          {"unit", kTrajectory[v].unit},
          {"mean", stat(mean)},
          {"sigma", stat(std::sqrt(variance))},
          {"max_abs", stat(max_abs)},
          {"time_of_max_s", stat(static_cast<double>(max_frame) * r.frame_s)}};
}

// A change of the selected navaid (INAVSL) at frame k and the horizontal estimate's transient after
// it, over the 20 s that follow (or up to the next change or the end): how far the error (estimate
// minus truth) moves from its value before the switch, its largest move in one frame, and when its
// 1 s mean last leaves 10 ft of where it settles (its mean over the window's last 5 s). The mean
// keeps the new navaid's noise out of the transient; the navaid's own slow error (an MLS error wanders
// by some 25 ft over tens of seconds) is in both, so "settled" is where the error is at the window's end.
struct Horizontal {
  std::size_t x, y;  // the IXNAV and IYNAV columns
};
constexpr std::size_t kSwitchWindowFrames = 400, kSettledFrames = 100, kMeanFrames = 20;
constexpr double kSettledFt = 10.0;

json switch_over(const RunResult& r, const ConfigRun& c, Horizontal cells, std::size_t navaid, std::size_t k,
                 std::size_t end) {
  const std::size_t n = r.cells.size();
  const std::size_t tx = trajectory_column("x"), ty = trajectory_column("y");
  const auto error = [&](std::size_t j) {
    return Eigen::Vector2d{c.at(j, cells.x, n) - c.trajectory[j * kTrajectory.size() + tx],
                           c.at(j, cells.y, n) - c.trajectory[j * kTrajectory.size() + ty]};
  };
  const Eigen::Vector2d before = error(k - 1);
  const std::size_t tail = std::min(kSettledFrames, end - k);
  Eigen::Vector2d settled = Eigen::Vector2d::Zero();
  for (std::size_t j = end - tail; j < end; ++j) settled += error(j) / static_cast<double>(tail);
  double moved = 0, largest_step = 0, settled_after = 0;
  Eigen::Vector2d previous = before;
  // The settling is judged on the error's mean over the last second, so that the new navaid's noise
  // (the estimate follows an MLS fix to a few feet) does not count as transient.
  Eigen::Vector2d second = Eigen::Vector2d::Zero();
  for (std::size_t j = k; j < end; ++j) {
    const Eigen::Vector2d e = error(j);
    moved = std::max(moved, (e - before).norm());
    largest_step = std::max(largest_step, (e - previous).norm());
    second += e;
    if (j >= k + kMeanFrames) second -= error(j - kMeanFrames);
    const Eigen::Vector2d mean = second / static_cast<double>(std::min(j - k + 1, kMeanFrames));
    if ((mean - settled).norm() > kSettledFt) settled_after = static_cast<double>(j - k + 1) * r.frame_s;
    previous = e;
  }
  return {{"time_s", static_cast<double>(k) * r.frame_s},
          {"from", c.at(k - 1, navaid, n)},
          {"to", c.at(k, navaid, n)},
          {"window_s", static_cast<double>(end - k) * r.frame_s},
          {"error_before_ft", json::array({before.x(), before.y()})},
          {"settled_ft", json::array({settled.x(), settled.y()})},
          {"step_ft", (before - settled).norm()},
          {"moved_ft", moved},
          {"largest_step_ft", largest_step},
          {"settled_after_s", settled_after}};
}

// Every change of the selected navaid after the first frame, in one configuration's flight.
json switch_overs(const RunResult& r, const ConfigRun& c, Horizontal cells, std::size_t navaid) {
  const std::size_t n = r.cells.size();
  std::vector<std::size_t> changes;
  for (std::size_t k = 1; k < c.frames; ++k)
    if (c.at(k, navaid, n) != c.at(k - 1, navaid, n)) changes.push_back(k);
  json out = json::array();
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const std::size_t next = i + 1 < changes.size() ? changes[i + 1] : c.frames;
    out.push_back(switch_over(r, c, cells, navaid, changes[i], std::min(next, changes[i] + kSwitchWindowFrames)));
  }
  return out;
}

// Null when the program has no navigation estimate (no routine declares IXNAV IYNAV IHNAV).
json navigation_error(const RunResult& r) {
  std::array<std::size_t, kNavigationAxes.size()> columns{};
  for (std::size_t i = 0; i < kNavigationAxes.size(); ++i) {
    const auto column = column_of(r.cell_names, kNavigationAxes[i].cell);
    if (!column) return nullptr;
    columns[i] = *column;
  }
  const double from_s = r.scenario->compare.navigation_from_s;
  const auto first = static_cast<std::size_t>(std::ceil(from_s / r.frame_s - 1e-9));
  const auto navaid = column_of(r.cell_names, "INAVSL");
  json configs = json::array();
  for (const ConfigRun& c : r.configs) {
    json axes = json::array();
    for (std::size_t i = 0; i < kNavigationAxes.size(); ++i)
      axes.push_back(axis_error(r, c, kNavigationAxes[i], columns[i], first));
    configs.push_back({{"config", c.name},
                       {"frames", c.frames > first ? c.frames - first : 0},
                       {"axes", axes},
                       {"switches", navaid ? switch_overs(r, c, {columns[0], columns[1]}, *navaid) : json::array()}});
  }
  return {{"from_s", from_s}, {"configs", configs}};
}

json contact(const aircraft::TouchdownRecord& t) {
  return {{"time_s", t.time_s}, {"x_ft", t.x_ft}, {"y_ft", t.y_ft}, {"sink_rate_fps", t.sink_rate_fps},
          {"theta_deg", aircraft::deg(t.theta_rad)}};
}

// The mains' touchdown with the first wheel contact inside it: a nose-low landing may run on its nose
// wheel long before the mains touch.
json touchdown(const ConfigRun& c) {
  if (!c.touchdown.occurred) return nullptr;
  json out = contact(c.touchdown);
  json first = nullptr;
  if (c.first_contact.occurred) {
    first = contact(c.first_contact);
    first["gear"] = c.first_contact.nose_first ? "nose" : "main";
  }
  out["first_contact"] = first;
  return out;
}

json configs(const RunResult& r) {
  json out = json::array();
  for (const ConfigRun& c : r.configs) {
    json forms = json::object();
    for (std::size_t i = 0; i < r.program->frame.size(); ++i)
      forms[std::string(r.program->frame[i])] = std::string(form_name(c.avionics->form(i)));
    out.push_back({{"name", c.name},
                   {"forms", forms},
                   {"frames", c.frames},
                   {"stop", c.stop.empty() ? json(nullptr) : json(c.stop)},
                   {"touchdown", touchdown(c)}});
  }
  return out;
}

}  // namespace

nlohmann::json comparison_document(const RunResult& r) {
  const Scenario& s = *r.scenario;
  json failures = json::array();
  json divergence = json::array();
  json trajectory = json::array();
  json touchdown = json::array();
  for (std::size_t i = 0; i < r.configs.size(); ++i)
    for (std::size_t j = i + 1; j < r.configs.size(); ++j) {
      for (json& d : cell_divergence(r, i, j, failures)) divergence.push_back(std::move(d));
      for (json& d : trajectory_divergence(r, i, j, failures)) trajectory.push_back(std::move(d));
      touchdown.push_back(touchdown_divergence(r, i, j, failures));
    }
  std::size_t frames = 0;
  for (const ConfigRun& c : r.configs) frames = std::max(frames, c.frames);
  const std::shared_ptr<const EmulatedProgram> emulated = r.emulated ? r.emulated : assemble(*r.program);
  json doc = {
      {"tool", "sharp"},
      {"version", SHARP_VERSION},
      {"scenario",
       {{"name", s.name},
        {"file", s.file.generic_string()},
        {"mode", mode_name(s.mode)},
        {"duration_s", s.duration_s},
        {"frame_s", r.frame_s},
        {"frames", frames},
        {"ic_frames", s.ic_frames},
        {"seed", s.seed},
        {"description", s.description},
        {"flying", s.mode != CompareMode::independent ? json(r.configs[r.flying].name) : json(nullptr)}}},
      {"configs", configs(r)},
      {"divergence", divergence},
      {"trajectory_divergence", trajectory},
      {"touchdown_divergence", touchdown},
      {"overflows", overflows(r, failures)},
      {"core", core(r, *emulated)},
      {"cycles", cycles(r, failures)},
      {"trajectories", trajectories(r)},
      {"navigation_error", navigation_error(r)},
  };
  doc["verdict"] = {{"pass", failures.empty()}, {"failures", failures}};
  return doc;
}

}  // namespace sharp::harness
