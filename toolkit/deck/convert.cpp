#include "deck/convert.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aircraft/core/aircraft.hpp"
#include "aircraft/units.hpp"
#include "common/common_block.hpp"
#include "deck/cells.hpp"
#include "aircraft/environment/airfield.hpp"
#include "harness/cells.hpp"
#include "harness/navaid_errors.hpp"

namespace sharp::deck {

namespace {

using harness::Phase;
using harness::PrintKind;

class Converter {
 public:
  Converter(const Deck& deck, const harness::Program& program) : deck_(deck), program_(program) {
    harness::Scenario& s = out_.scenario;
    s.file = deck.file;
    s.name = deck.file.stem().string();
    s.description = fmt::format("the job deck {}", deck.file.filename().string());
    s.duration_s = 0;
    s.ic_frames = 0;
    s.configs = {harness::Configuration::uniform(harness::Form::fixed)};  // the 360's NEWFI program
    s.trim.max_iterations = kDefaultTrimCycles;
    s.trim_in_wind = false;  // TRIM solves in still air; a WIND card's wind meets the aircraft at operate
  }

  Conversion run() {
    for (const Item& item : deck_.items) {
      if (ended_) break;
      std::visit([this](const auto& i) { take(i); }, item);
    }
    finish_wind();
    finish_montecarlo();
    finish_trajectory();
    std::stable_sort(out_.scenario.events.begin(), out_.scenario.events.end(),
                     [](const harness::Event& a, const harness::Event& b) { return a.time_s < b.time_s; });
    if (!errors_.empty()) throw SourceError(first_error_, errors_);
    return std::move(out_);
  }

 private:
  static constexpr int kDefaultTrimCycles = 500;  // section 4.4: TRIM's default
  static constexpr double kIterationLimit = 30;   // B-3: "Present limit on iteration number is 30"
  static constexpr double kLastMode = 15;         // IMDSWT(1,j): modes 0 .. 15 press ID(1) .. ID(16)

  void error(const SourcePos& pos, const std::string& message) {
    if (errors_.empty()) {
      first_error_ = pos;
      errors_ = message;
    } else {
      errors_ += fmt::format("\n{}: {}", pos.str(), message);
    }
  }
  void note(const SourcePos& pos, const std::string& message) {
    out_.notes.push_back(fmt::format("{}: {}", pos.str(), message));
  }

  Phase phase() const { return operating_ ? Phase::operate : trimmed_ ? Phase::trim : Phase::ic; }
  void print(PrintKind kind, const SourcePos& pos, std::string text = {}) {
    out_.scenario.outputs.prints.push_back({kind, phase(), time_s_, std::move(text), pos});
  }

  void take(const JobCard& j) {
    note(j.pos, fmt::format("job-control card {} skipped{}", j.name, j.name == "MMSG" ? " (operator message: " + j.text + ")" : ""));
  }

  void take(const Qualify& q) {
    if (!program_.find(q.routine)) {
      std::string known;
      for (const harness::RoutineSpec& r : program_.routines) known += (known.empty() ? "" : ", ") + std::string(r.name);
      error(q.routine_pos, fmt::format("QUALIFY names {}, which is not a routine of the program (known: {})", q.routine, known));
      return;
    }
    harness::Event e;
    e.cycle = q.count;
    e.time_s = (q.count - 1) * aircraft::kCycleSeconds;
    for (const Assignment& a : q.set) {
      if (!harness::find_cell(*program_.block, a.cell)) {
        error(a.pos, fmt::format("the STL common block has no cell {}", a.cell));
        continue;
      }
      e.set.push_back({a.cell, a.value, a.pos});
      watch_trajectory(a.cell, a.value, a.pos);
    }
    note(q.pos, fmt::format("QUALIFY {}$$ AT {}: applied before the avionics run of operate cycle {}", q.routine,
                            q.label, q.count));
    out_.scenario.events.push_back(std::move(e));
  }

  void take(const Command& c) {
    harness::Scenario& s = out_.scenario;
    switch (c.kind) {
      case CommandKind::icrn:
        if (operating_)
          return error(c.pos, "ICRN after OPRN: the I.C. cycles come before operate (card out of place; to fly the "
                              "flight again, put LOOP n before the first ICRN)");
        s.ic_frames += static_cast<int>(c.argument);
        return;
      case CommandKind::trim:
        if (operating_) return error(c.pos, "TRIM after OPRN: the trim comes before operate (card out of place)");
        s.trim.max_iterations = c.has_argument ? static_cast<int>(c.argument) : s.trim.max_iterations;
        s.trim_pos = c.pos;
        trimmed_ = true;
        return print(PrintKind::trim, c.pos);
      case CommandKind::oprn:
        if (c.argument <= time_s_ + 1e-9)
          return error(c.pos, fmt::format("OPRN {:g}: the run is already at {:g} s (OPRN operates until the time given)",
                                          c.argument, time_s_));
        operating_ = true;
        time_s_ = c.argument;
        s.duration_s = c.argument;
        return;
      case CommandKind::prnt: {
        static constexpr PrintKind kPrints[] = {PrintKind::basic_commons, PrintKind::initial_condition, PrintKind::avionics};
        return print(kPrints[static_cast<int>(c.argument) - 2], c.pos);
      }
      case CommandKind::dync: return print(PrintKind::dynamic_check, c.pos);
      case CommandKind::mesg: return print(PrintKind::message, c.pos, c.text);
      case CommandKind::end: ended_ = true; return;
    }
  }

  // The Monte Carlo cards declare the campaign: they come before operate, once each (DISP blocks add up).
  bool before_operate(const SourcePos& pos, std::string_view card) {
    if (operating_) error(pos, fmt::format("{} after OPRN: the Monte Carlo option is declared before operate (card out of place)", card));
    return !operating_;
  }

  void take(const Loop& l) {
    if (!before_operate(l.pos, "LOOP")) return;
    if (loop_) return error(l.pos, fmt::format("a second LOOP card (the first is at line {})", loop_->pos.line));
    loop_ = l;
    note(l.pos, fmt::format("LOOP {}: `sharp run` flies the nominal flight once, `sharp montecarlo` flies the {} runs",
                            l.runs, l.runs));
  }

  void take(const StatPoints& p) {
    if (!before_operate(p.pos, "STAT")) return;
    if (stat_) return error(p.pos, fmt::format("a second STAT card (the first is at line {})", stat_->pos.line));
    stat_ = p;
  }

  void take(const DispersionBlock& b) {
    if (!before_operate(b.pos, "DISP")) return;
    if (!first_disp_) first_disp_ = b.pos;
    for (const DispersionCard& c : b.cards) vary(c);
  }

  // The target a deck cell varies as, and the factor from the cell's unit to the target's.
  struct Target {
    std::string name;
    double scale = 1;
  };
  static std::optional<Target> target_of(Use use) {
    switch (use) {
      case Use::trim_x: return Target{"trim.x_ft"};
      case Use::trim_y: return Target{"trim.y_ft"};
      case Use::trim_height: return Target{"trim.height_ft"};
      case Use::trim_veq: return Target{"trim.veq_kt"};
      case Use::trim_gamma: return Target{"trim.gamma_deg"};
      case Use::trim_psi: return Target{"trim.psi_deg"};
      case Use::wind_speed: return Target{"environment.wind_kt", 1 / aircraft::kFpsPerKt};  // VOS is in ft/s
      case Use::turbulence: return Target{"environment.turbulence"};
      default: return std::nullopt;
    }
  }

  void vary(const DispersionCard& c) {
    const std::string cell = fmt::format("{}({})", common_name(c.common), c.index);
    Target target;
    if (c.common == Common::IST) {
      if (!program_.block->covering(c.index))
        return error(c.pos, fmt::format("IST({}) is not a cell of the STL common block", c.index));
      target.name = "stl." + harness::cell_name(*program_.block, c.index);
    } else {
      const CellInfo* info = find_cell(c.common, c.index);
      if (!info) return error(c.pos, fmt::format("{} is not a cell the report names (Appendix A, B-1 to B-3)", cell));
      const auto t = target_of(info->use);
      if (!t)
        return error(c.pos, fmt::format("{} {} cannot vary from run to run: DISP varies the initial condition (A(232), "
                                        "A(233), A(238) to A(241)), the wind speed VOS BT(49), the turbulence ITURB IB(4) "
                                        "and STL cells IST(n)", cell, info->name));
      target = *t;
      if (info->use == Use::wind_speed) wind_varied_ = c.pos;
    }
    for (const Varied& v : varied_)
      if (v.target == target.name)
        return error(c.pos, fmt::format("{} varies twice (the first DISP card at line {})", cell, v.pos.line));
    Varied v{target.name, c.spread, 0, {}, {}, {}, c.pos};
    const bool turbulence = target.name == "environment.turbulence";
    if (turbulence != (c.spread == Spread::choice))
      return error(c.pos, turbulence ? fmt::format("{} ITURB varies by CHOICE 0 1 (none, light)", cell)
                                     : fmt::format("{} varies by NORMAL or UNIFORM; CHOICE is for ITURB IB(4)", cell));
    const std::vector<double>& n = c.numbers;
    if (c.spread == Spread::choice) {
      for (double x : n) {
        if (x != 0 && x != 1) return error(c.pos, fmt::format("{} ITURB = {:g}: the deck's turbulence is 0 (none) or 1 (light)", cell, x));
        v.values.emplace_back(x == 0 ? "none" : "light");
      }
    } else if (c.spread == Spread::normal) {
      v.sigma = n[0] * target.scale;
      if (n.size() == 3) v.min = n[1] * target.scale, v.max = n[2] * target.scale;
    } else {
      v.min = n[0] * target.scale;
      v.max = n[1] * target.scale;
    }
    varied_.push_back(std::move(v));
  }

  void finish_montecarlo() {
    if (!loop_) {
      if (stat_) error(stat_->pos, "STAT without LOOP: the statistics points belong to a Monte Carlo deck (LOOP n)");
      if (first_disp_) error(*first_disp_, "DISP without LOOP: what varies from run to run belongs to a Monte Carlo deck (LOOP n)");
      return;
    }
    if (wind_varied_ && iwind_ != 2) error(*wind_varied_, "DISP varies VOS BT(49), but IWIND IB(13) is not 2: there is no wind to vary");
    out_.montecarlo = MonteCarlo{loop_->pos, loop_->runs, stat_, varied_};
  }

  void take(const DataBlock& b) {
    for (const DataCard& c : b.cards) card(c);
  }

  void card(const DataCard& c) {
    if (c.common == Common::IST) return stl_card(c);
    const CellInfo* info = find_cell(c.common, c.index);
    const std::string cell = fmt::format("{}({})", common_name(c.common), c.index);
    if (!info) return error(c.pos, fmt::format("{} is not a cell the report names (Appendix A, B-1 to B-3)", cell));
    if ((c.common == Common::IA || c.common == Common::IB) && c.value != std::floor(c.value))
      return error(c.pos, fmt::format("{} {} is an integer cell: {:g} is not an integer", cell, info->name, c.value));
    if (operating_ && !runtime(info->use))
      return error(c.pos, fmt::format("{} {} is part of the initial condition: it cannot change after OPRN (card out of place)",
                                      cell, info->name));
    apply(c, cell, *info);
  }

  static bool runtime(Use u) {
    return u == Use::dynamic_print || u == Use::time_history || u == Use::close_tape || u == Use::accepted;
  }

  void apply(const DataCard& c, const std::string& cell, const CellInfo& info) {
    aircraft::TrimRequest& t = out_.scenario.trim;
    harness::Outputs& o = out_.scenario.outputs;
    const double v = c.value;
    switch (info.use) {
      case Use::trim_veq: t.veq_kt = v; return;
      case Use::trim_psi: t.psi_deg = v; return;
      case Use::trim_gamma: t.gamma_deg = v; return;
      case Use::trim_gamma_h: t.gamma_h_deg = v; return;
      case Use::runway_elevation:
        if (v < harness::kLowestRunwayFt || v > harness::kHighestRunwayFt)
          return error(c.pos, fmt::format("{} {} = {:g}: the runway is {:g} to {:g} ft above sea level", cell, info.name, v,
                                          harness::kLowestRunwayFt, harness::kHighestRunwayFt));
        out_.scenario.environment.runway_elevation_ft = v;
        return;
      case Use::gear_nose_z: return wheel_height(c, cell, info, out_.scenario.aircraft.nose_wheel_z_ft);
      case Use::gear_main_z: return wheel_height(c, cell, info, out_.scenario.aircraft.main_wheel_z_ft);
      case Use::trim_x: t.x_ft = v; return;
      case Use::trim_y: t.y_ft = v; return;
      case Use::trim_height: t.height_ft = v; return;
      case Use::trim_flaps: t.flaps_deg = v; return;
      case Use::trim_gear: t.gear_down = v != 0; return;
      case Use::trim_deltrim_min: t.limits.deltrim_min_rad = v; return;
      case Use::trim_deltrim_max: t.limits.deltrim_max_rad = v; return;
      case Use::trim_pclp_min: t.limits.pclp_min_deg = v; return;
      case Use::trim_pclp_max: t.limits.pclp_max_deg = v; return;
      case Use::trim_theta_min: t.limits.theta_min_deg = v; return;
      case Use::trim_theta_max: t.limits.theta_max_deg = v; return;
      case Use::wind_speed: vos_fps_ = v; vos_pos_ = c.pos; return;
      case Use::wind_select: return wind_select(c, cell);
      case Use::wind_to_mag: return wind_direction(c, cell, info, v * aircraft::kDegPerRad + 180);
      case Use::wind_from_runway:
        return wind_direction(c, cell, info,
                              (v + aircraft::environment::stoland_airfield().runway_heading_mag_rad) *
                                  aircraft::kDegPerRad);
      case Use::error_term: return error_term(c, cell, info);
      case Use::turbulence:
        if (v == 0) out_.scenario.environment.turbulence.reset();
        else out_.scenario.environment.turbulence = aircraft::environment::TurbulenceSeverity::light;
        return;
      case Use::dynamic_print: return switch_at(v, o.dynamic_print_s);
      case Use::time_history: return switch_at(v, o.time_history_s);
      case Use::close_tape:
        if (v != 0) o.time_history_end_s = time_s_;
        return;
      case Use::blade_stop:
        if (v != 1) error(c.pos, fmt::format("{} IDLEBT = {:g}: this aircraft flies with the blade-angle stop in (1)", cell, v));
        return;
      case Use::solved:
        return note(c.pos, fmt::format("{} {} = {:g} is the trim's starting guess: the trim solves it", cell, info.name, v));
      case Use::accepted: return note(c.pos, fmt::format("{} {} = {:g} is echoed: {}", cell, info.name, v, info.meaning));
      case Use::computed:
        return error(c.pos, fmt::format("{} {} ({}) is computed by the model every cycle: a deck cannot set it", cell,
                                        info.name, info.meaning));
      case Use::fixed_data:
        return error(c.pos, fmt::format("{} {} ({}): the C-8A data are compiled in (aircraft/core/c8a_data.cpp)", cell,
                                        info.name, info.meaning));
      case Use::pending:
        return error(c.pos, fmt::format("{} {} ({}) is not available yet: {}", cell, info.name, info.meaning, info.evidence));
    }
  }

  // ZNG, ZRG, ZLG: a tyre's height below the CG; the two mains' must agree (one height in the model).
  void wheel_height(const DataCard& c, const std::string& cell, const CellInfo& info, std::optional<double>& out) {
    if (!aircraft::valid_wheel_height(c.value))
      return error(c.pos, fmt::format("{} {} = {:g}: the wheel's height below the CG is above 0 and at most {:g} ft", cell,
                                      info.name, c.value, aircraft::kWheelHeightMaxFt));
    if (out && *out != c.value && info.use == Use::gear_main_z)
      return error(c.pos, fmt::format("{} {} = {:g}: the main wheels share one height here, and the other main's is {:g}",
                                      cell, info.name, c.value, *out));
    out = c.value;
  }

  void switch_at(double v, std::optional<double>& from) const {
    if (v != 0) from = time_s_;
    else from.reset();
  }

  void wind_select(const DataCard& c, const std::string& cell) {
    const int mode = static_cast<int>(c.value);
    if (mode != 1 && mode != 2) {
      return error(c.pos, fmt::format("{} IWIND = {}: only 1 (zero wind) and 2 (the STOLAND altitude-variable wind) exist "
                                      "here", cell, mode));
    }
    iwind_ = mode;
  }

  // PSIWND and AMWP are two spellings of the wind's direction: the scenario keeps one, where it comes
  // from, from magnetic north, in [0, 360).
  void wind_direction(const DataCard& c, const std::string& cell, const CellInfo& info, double from_deg) {
    if (wind_direction_)
      return error(c.pos, fmt::format("{} {} gives the wind's direction again (the first at line {})", cell, info.name,
                                      wind_direction_->line));
    wind_direction_ = c.pos;
    out_.scenario.environment.wind_from_deg = std::fmod(std::fmod(from_deg, 360.0) + 360.0, 360.0);
  }

  void error_term(const DataCard& c, const std::string& cell, const CellInfo& info) {
    const harness::ErrorTerm* term = harness::find_error_term(info.term);
    if (!term) throw Error(fmt::format("deck cell {} names the error term {}, which no navaid has", cell, info.term));
    if (c.value < term->floor)
      return error(c.pos, fmt::format("{} {} = {:g}: {} is at least {:g} {}", cell, info.name, c.value, info.meaning,
                                      term->floor, term->unit));
    out_.scenario.environment.errors.terms[std::string(info.term)] = c.value;
  }

  void finish_wind() {
    harness::EnvironmentChoice& e = out_.scenario.environment;
    if (iwind_ == 2) {
      if (!(vos_fps_ > 0)) return error(vos_pos_, "IWIND = 2 needs the wind speed VOS, BT(49) (ft/s), above 0");
      e.wind_kt = vos_fps_ / aircraft::kFpsPerKt;
    } else if (vos_fps_ != 0) {
      note(vos_pos_, "BT(49) VOS is set but IWIND is not 2: no wind");
    }
  }

  void stl_card(const DataCard& c) {
    const common::CommonBlock& block = *program_.block;
    if (!block.covering(c.index))
      return error(c.pos, fmt::format("IST({}) is not a cell of the STL common block: no routine of this program "
                                      "names it",
                                      c.index));
    if (const std::string fault = mode_switch_fault(*block.covering(c.index), c.index, c.value); !fault.empty())
      return error(c.pos, fault);
    const std::string name = harness::cell_name(block, c.index);
    watch_trajectory(name, c.value, c.pos);
    if (!operating_) {  // a cell set twice keeps its last value, as a scenario file's [stl] table can only say
      std::vector<harness::CellValue>& cells = out_.scenario.cells;
      std::erase_if(cells, [&](const harness::CellValue& v) { return v.cell == name; });
      cells.push_back({name, c.value, c.pos});
      return;
    }
    harness::Event e;
    e.time_s = time_s_;
    e.set.push_back({name, c.value, c.pos});
    out_.scenario.events.push_back(std::move(e));
  }

  // A deck that flies the 4D guidance (sets a cell of G4DBEG or the 4D autopilot, IG4..., the capture's
  // ICP, or presses FULL AUTO, ID(2)) and loads no waypoints flies EBLOCK's stored trajectory.
  void watch_trajectory(std::string_view cell, double value, const SourcePos& pos) {
    const bool four_d = cell.starts_with("IG4") || cell == "ICP" || (cell == "ID(2)" && value != 0);
    if (four_d && !four_d_) four_d_ = pos;
    if (cell.starts_with("IWP") || cell == "INWP") waypoints_given_ = true;
  }

  void finish_trajectory() {
    const std::vector<harness::Waypoint>& stored = program_.stored_trajectory;
    if (!four_d_ || waypoints_given_ || stored.empty()) return;
    harness::append_waypoint_cells(stored, std::nullopt, *four_d_, std::vector<SourcePos>(stored.size(), *four_d_),
                                   out_.scenario.cells);
    note(*four_d_, fmt::format("the 4D guidance flies EBLOCK's stored trajectory ({} waypoints, docs/decks.md "
                               "\"Examples 4 and 5\"): the deck loads none", stored.size()));
  }

  // IMDSWT(1,j) is a mode number, IMDSWT(2,j) the iteration that presses it (B-3, docs/routines.md
  // INPUT): the 360's limits are the deck's, though this INPUT counts further.
  static std::string mode_switch_fault(const common::CellSpec& spec, int cell, double value) {
    if (spec.name != "IMDSWT") return {};
    const int element = cell - spec.cell + 1;
    const int j = (element + 1) / 2;
    if (element % 2 == 1) {
      if (value != std::floor(value) || value < 0 || value > kLastMode)
        return fmt::format("IMDSWT(1,{}) = {:g} is not a mode number (0 to 15, the buttons ID(1) to ID(16), B-3)", j, value);
      return {};
    }
    if (value != std::floor(value) || value < 0)
      return fmt::format("IMDSWT(2,{}) = {:g} is not an iteration number (a whole number of operate cycles)", j, value);
    if (value > kIterationLimit)
      return fmt::format("IMDSWT(2,{}) = {:g}: the present limit on iteration number is {:g} (Appendix B-3)", j, value,
                         kIterationLimit);
    return {};
  }

  const Deck& deck_;
  const harness::Program& program_;
  Conversion out_;
  std::string errors_;
  SourcePos first_error_;
  double time_s_ = 0;
  bool operating_ = false, trimmed_ = false, ended_ = false;
  int iwind_ = 1;
  double vos_fps_ = 0;
  std::optional<SourcePos> wind_direction_;
  SourcePos vos_pos_;
  std::optional<Loop> loop_;
  std::optional<StatPoints> stat_;
  std::optional<SourcePos> first_disp_, wind_varied_, four_d_;
  bool waypoints_given_ = false;
  std::vector<Varied> varied_;
};

}  // namespace

Conversion to_scenario(const Deck& deck, const harness::Program& program) { return Converter(deck, program).run(); }

}  // namespace sharp::deck
