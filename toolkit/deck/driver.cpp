#include "deck/driver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "aircraft/core/printout.hpp"
#include "aircraft/units.hpp"
#include "common/common_block.hpp"
#include "deck/cells.hpp"
#include "harness/cells.hpp"
#include "harness/run.hpp"
#include "support/error.hpp"

namespace sharp::deck {

namespace {

using aircraft::fortran_e;
using harness::Phase;
using harness::Print;
using harness::PrintKind;

constexpr int kFramesPerSecond = 20;

std::string banner(std::string_view title) {
  const std::string rule(40, '*');
  return fmt::format("{0}\n*{1:^38}*\n{0}\n", rule, title);
}

// The trim fields of a scenario with the deck cells that set them: the input echo.
struct EchoField {
  Use use;
  double value;
};

// One value of the dynamic print (Table 4.3's OPRN output, reconstructed: docs/decks.md).
struct Column {
  std::string_view name;
  int width;
  int precision;  // < 0: FORTRAN E format
};
constexpr std::array<Column, 13> kDynamicColumns{{
    {"TIME", 7, 2}, {"PHI", 8, 3},   {"XC", 7, 0},   {"THET", 8, 3}, {"YC", 6, 0},    {"PSI", 7, 2},   {"DELCS", 7, 0},
    {"HC", 7, 0},   {"GAMV", 7, 2},  {"ALFA", 7, 2}, {"VCAS", 7, 2}, {"THRTE", 7, 3}, {"THS", 12, -1},
}};

class Driver final : public harness::FlightWatch {
 public:
  Driver(const harness::Program& program, const harness::Scenario& scenario, std::ostream& out,
         const std::filesystem::path& out_dir)
      : program_(program), scenario_(scenario), out_(out), out_dir_(out_dir) {
    const common::CommonBlock& block = *program.block;
    for (std::string_view name : {"IXCG", "IYCG", "IDELCS", "IHCG", "ITHRTE"}) {
      const auto cell = harness::find_cell(block, name);
      if (!cell) throw Error(fmt::format("the program's STL common block has no cell {}", name));
      cells_.push_back(*cell);
    }
    for (const std::string& name : scenario.outputs.history_cells) {
      const auto cell = harness::find_cell(block, name);
      if (!cell)
        throw SourceError(scenario.outputs.history_cells_pos,
                          fmt::format("history_cells: the program's STL common block has no cell {}", name));
      history_cells_.push_back(*cell);
    }
  }

  void echo() {
    const aircraft::TrimRequest& t = scenario_.trim;
    out_ << banner("INPUT DATA");
    const EchoField fields[] = {{Use::trim_veq, t.veq_kt}, {Use::trim_psi, t.psi_deg},  {Use::trim_gamma, t.gamma_deg},
                                {Use::trim_x, t.x_ft},     {Use::trim_y, t.y_ft},      {Use::trim_height, t.height_ft},
                                {Use::trim_flaps, t.flaps_deg}};
    for (const EchoField& f : fields) echo_line(*cell_for(f.use), fortran_e(f.value));
    // A deck that gives them sets them; at zero they are the defaults and are left out.
    if (t.gamma_h_deg != 0) echo_line(*cell_for(Use::trim_gamma_h), fortran_e(t.gamma_h_deg));
    if (const double h = scenario_.environment.runway_elevation_ft; h != 0)
      echo_line(*cell_for(Use::runway_elevation), fortran_e(h));
    if (t.gear_down) echo_line(*cell_for(Use::trim_gear), *t.gear_down ? "1" : "0");
    if (const auto z = scenario_.aircraft.nose_wheel_z_ft) echo_line(*cell_for(Use::gear_nose_z), fortran_e(*z));
    if (const auto z = scenario_.aircraft.main_wheel_z_ft)
      for (const CellInfo& row : cell_table())
        if (row.use == Use::gear_main_z) echo_line(row, fortran_e(*z));
    std::vector<std::pair<int, const harness::CellValue*>> cells;  // in cell order, as a scenario file has no other
    for (const harness::CellValue& c : scenario_.cells)
      cells.emplace_back(harness::find_cell(*program_.block, c.cell).value_or(0), &c);
    std::stable_sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [cell, c] : cells)
      out_ << fmt::format("DATA INPUT TO {:<10} COMMON = {:>11}  {}\n", fmt::format("IST({})", cell), fortran_e(c->value),
                          c->cell);
    out_ << '\n';
  }

  void trimmed(const aircraft::AircraftModel& model, const aircraft::TrimResult& trim) override {
    model_ = &model;
    trim_ = trim;
  }

  void frame(double time_s, const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) override {
    const bool start = time_s == 0;
    if (start) return start_of_operate(aircraft, flying);
    time_s_ = time_s;
    ++frames_;
    if (history_ && in_history(time_s)) history_row(time_s, aircraft, flying);
    if (scenario_.outputs.dynamic_print_s && time_s >= *scenario_.outputs.dynamic_print_s - 1e-9 &&
        frames_ % kFramesPerSecond == 0)
      dynamic_line(time_s, aircraft, flying);
    const bool stopped = !flying.stop.empty();
    if (stopped) out_ << fmt::format("\nOPERATE ENDED: {}\n", flying.stop);
    for (; next_ < prints_.size() && (stopped || prints_[next_]->time_s <= time_s + 1e-9); ++next_)
      print(*prints_[next_], aircraft, flying);
    out_.flush();
  }

  double time() const { return time_s_; }

 private:
  void echo_line(const CellInfo& c, const std::string& value) {
    out_ << fmt::format("DATA INPUT TO {:<10} COMMON = {:>11}  {}\n", fmt::format("{}({})", common_name(c.common), c.index),
                        value, c.name);
  }
  void start_of_operate(const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) {
    if (scenario_.ic_frames > 0) out_ << fmt::format("I.C. RUN OF {} CYCLES\n\n", scenario_.ic_frames);
    for (const Print& p : scenario_.outputs.prints)
      if (p.phase == Phase::ic) print(p, aircraft, flying);
    for (const Print& p : scenario_.outputs.prints)
      if (p.phase == Phase::trim) print(p, aircraft, flying);
    for (const Print& p : scenario_.outputs.prints)
      if (p.phase == Phase::operate) prints_.push_back(&p);
    if (scenario_.outputs.time_history_s) open_history();
    out_.flush();
  }

  void print(const Print& p, const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) {
    const bool before = p.phase != Phase::operate;
    switch (p.kind) {
      case PrintKind::trim:
        out_ << banner("TRIM MODE") << fmt::format("TRIM IS SUCCESSFUL AFTER {} CYCLES\n\n", trim_.iterations);
        return;
      case PrintKind::initial_condition:
        if (p.phase == Phase::ic) out_ << "(before TRIM: the run starts from the trim of this initial condition, docs/decks.md)\n";
        out_ << (before ? aircraft::initial_condition_printout(*model_, trim_.state, trim_.evaluation, trim_.air)
                        : aircraft::initial_condition_printout(aircraft.model(), aircraft.state(), aircraft.evaluation(),
                                                               aircraft.air()))
             << '\n';
        return;
      case PrintKind::basic_commons: return basic_commons(before ? trim_.state : aircraft.state(), aircraft);
      case PrintKind::avionics: return avionics(flying);
      case PrintKind::message: out_ << fmt::format("MESSAGE: {}\n\n", p.text); return;
      case PrintKind::dynamic_check:
        out_ << "DYNAMIC CHECK\n";
        dynamic_header();
        dynamic_row(before ? 0 : time_s_, aircraft, flying);
        out_ << '\n';
        return;
    }
  }

  void basic_commons(const aircraft::AircraftState& s, const aircraft::Aircraft& aircraft) {
    const aircraft::AvionicsSignals a = aircraft.signals();
    const Eigen::Vector3d euler = s.body.euler();
    const std::array<std::pair<std::string_view, double>, 14> v{{
        {"A(174) XR", s.body.x[0]},
        {"A(175) YR", s.body.x[1]},
        {"A(176) HR", -s.body.x[2]},
        {"A(230) PHI", aircraft::deg(euler[0])},
        {"A(231) THET", aircraft::deg(euler[1])},
        {"A(232) PSI", aircraft::deg(euler[2])},
        {"A(238) VEQ", a.equivalent_airspeed_kt},
        {"BT(10) THP", s.engines[0].thrust_lb},
        {"BT(11) THS", s.engines[1].thrust_lb},
        {"BT(12) RPMP", s.engines[0].rpm},
        {"BT(13) RPMS", s.engines[1].rpm},
        {"BT(24) DE", s.controls.elevator_deg},
        {"BT(27) DF", s.controls.flap_deg},
        {"BT(35) PCLP", s.controls.pclp_deg},
    }};
    out_ << "BASIC COMMONS\n";
    for (std::size_t i = 0; i < v.size(); ++i)
      out_ << fmt::format("{:<12}= {:>11}{}", v[i].first, fortran_e(v[i].second),
                          i % 3 == 2 || i + 1 == v.size() ? "\n" : "   ");
    out_ << '\n';
  }

  void avionics(const harness::ConfigRun& flying) {
    const common::CommonBlock& block = *program_.block;
    out_ << fmt::format("1819A VARIABLES ({}, {:.2f} s)\n", flying.name, time_s_);
    int column = 0;
    const std::vector<int> cells = program_.cells();
    for (int cell : cells) {
      out_ << fmt::format("{:<10}{:>5} {:>12.5g} {:>7o}", harness::cell_name(block, cell), cell, flying.avionics->get(cell),
                          flying.avionics->word(cell).bits());
      ++column;
      out_ << (column % 3 == 0 || column == static_cast<int>(cells.size()) ? "\n" : "   ");
    }
    out_ << '\n';
  }

  void dynamic_header() {
    std::string h;
    for (const Column& c : kDynamicColumns) h += fmt::format("{:>{}}", c.name, c.width);
    out_ << h << '\n';
  }

  std::array<double, kDynamicColumns.size()> dynamic_values(double t, const aircraft::Aircraft& aircraft,
                                                           const harness::ConfigRun& flying) const {
    const aircraft::AvionicsSignals a = aircraft.signals();
    const harness::Avionics& av = *flying.avionics;
    return {t,
            a.phi_deg,
            static_cast<double>(av.word(cells_[0]).value()),
            a.theta_deg,
            static_cast<double>(av.word(cells_[1]).value()),
            a.psi_deg,
            static_cast<double>(av.word(cells_[2]).value()),
            static_cast<double>(av.word(cells_[3]).value()),
            gamma_deg(aircraft),
            a.alpha_deg,
            a.calibrated_airspeed_kt,
            av.get(cells_[4]),
            aircraft.state().engines[1].thrust_lb};
  }

  static double gamma_deg(const aircraft::Aircraft& aircraft) {
    const aircraft::RigidBodyState& b = aircraft.state().body;
    const Eigen::Vector3d v = b.attitude() * Eigen::Vector3d(b.velocity());
    return aircraft::deg(std::asin(std::clamp(-v.z() / std::max(v.norm(), 1e-9), -1.0, 1.0)));
  }

  void dynamic_row(double t, const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) {
    const auto v = dynamic_values(t, aircraft, flying);
    std::string row;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Column& c = kDynamicColumns[i];
      row += c.precision < 0 ? fmt::format("{:>{}}", fortran_e(v[i]), c.width)
                             : fmt::format("{:>{}.{}f}", v[i], c.width, c.precision);
    }
    out_ << row << '\n';
  }

  void dynamic_line(double t, const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) {
    if (!dynamic_started_) {
      out_ << fmt::format("\nDYNAMIC PRINT (IDYNPR = 1, {}):\n", flying.name);
      dynamic_header();
      dynamic_started_ = true;
    }
    dynamic_row(t, aircraft, flying);
  }

  bool in_history(double t) const {
    const harness::Outputs& o = scenario_.outputs;
    return t >= *o.time_history_s - 1e-9 && (!o.time_history_end_s || t < *o.time_history_end_s - 1e-9);
  }

  void open_history() {
    std::filesystem::create_directories(out_dir_.empty() ? "." : out_dir_);
    const std::filesystem::path file = (out_dir_.empty() ? std::filesystem::path(".") : out_dir_) /
                                       (scenario_.name + "-history.csv");
    history_.open(file, std::ios::binary);
    if (!history_) throw Error("cannot write the time history " + file.string());
    history_ << "time_s";
    for (const Column& c : kDynamicColumns)
      if (c.name != "TIME") history_ << ',' << c.name;
    for (const std::string& name : scenario_.outputs.history_cells) history_ << ',' << name;
    history_ << '\n';
  }

  void history_row(double t, const aircraft::Aircraft& aircraft, const harness::ConfigRun& flying) {
    const auto v = dynamic_values(t, aircraft, flying);
    std::string row = fmt::format("{:.2f}", t);
    for (std::size_t i = 1; i < v.size(); ++i) row += fmt::format(",{}", v[i]);
    for (const int cell : history_cells_) row += fmt::format(",{}", flying.avionics->get(cell));
    history_ << row << '\n';
  }

  const harness::Program& program_;
  const harness::Scenario& scenario_;
  std::ostream& out_;
  std::filesystem::path out_dir_;
  std::vector<int> cells_;  // IXCG, IYCG, IDELCS, IHCG, ITHRTE
  std::vector<int> history_cells_;  // the scenario's [output] history_cells
  const aircraft::AircraftModel* model_ = nullptr;
  aircraft::TrimResult trim_;
  std::vector<const Print*> prints_;  // the operate-phase ones, in time order
  std::size_t next_ = 0;
  double time_s_ = 0;
  std::uint64_t frames_ = 0;
  bool dynamic_started_ = false;
  std::ofstream history_;
};

}  // namespace

double drive(const harness::Program& program, const harness::Scenario& scenario, std::ostream& out,
             const std::filesystem::path& out_dir) {
  harness::Scenario flown = scenario;
  // The print-outs follow one computer: the flying configuration, else the first.
  const auto flyer = std::find_if(flown.configs.begin(), flown.configs.end(),
                                  [&](const harness::Configuration& c) { return c.name == flown.flying; });
  flown.configs = {flyer == flown.configs.end() ? flown.configs.front() : *flyer};
  flown.flying.clear();
  if (flown.mode == harness::CompareMode::both) flown.mode = harness::CompareMode::independent;
  // Nothing asked for: the trim, the state it starts from and the state it ends in.
  if (flown.outputs.prints.empty()) {
    flown.outputs.prints = {{PrintKind::trim, Phase::trim, 0, {}, {}}, {PrintKind::initial_condition, Phase::trim, 0, {}, {}}};
    if (flown.duration_s > 0) flown.outputs.prints.push_back({PrintKind::initial_condition, Phase::operate, flown.duration_s, {}, {}});
  }
  Driver driver(program, flown, out, out_dir);
  driver.echo();
  harness::RunOptions options;
  options.watch = &driver;
  (void)harness::run(program, flown, options);
  return driver.time();
}

}  // namespace sharp::deck
