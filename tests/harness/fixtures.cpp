#include "fixtures.hpp"

#include <algorithm>
#include <ratio>

#include <catch2/catch.hpp>

#include "avionics-fixed/program.hpp"
#include "avionics-fixed/stl.hpp"
#include "common/common_block.hpp"
#include "fixed/fixed.hpp"
#include "harness/scenario.hpp"
#include "support/error.hpp"

namespace sharp::harness::fixtures {

namespace {

using MisscaledAttitude = fixed::Scaled<std::ratio<46080>, fixed::unit::deg>;
constexpr int kMonitorCell = 1400;  // the report's IA(1400)'s last cell, free in the STL table (1600 is IWPNXT)
inline constexpr fixed::Cell<MisscaledAttitude> IMISCL{"IMISCL", kMonitorCell};
inline constexpr fixed::Routine kPitmis{"PITMIS"};

template <fixed::policy P>
void pitmis(fixed::CellBlock stl) {
  const fixed::RoutineScope<P> routine{kPitmis};
  auto theta = fixed::bind<P>(stl::ITHETA, stl);
  auto monitor = fixed::bind<P>(IMISCL, stl);
  monitor = fixed::rescale<std::ratio<46080>>(theta);  // seven doublings: overflows beyond 2.84 deg
}
template void pitmis<fixed::untraced>(fixed::CellBlock);
template void pitmis<fixed::recording>(fixed::CellBlock);
template void pitmis<fixed::trapping>(fixed::CellBlock);

void pitmis_float(FloatBlock c) { at(c, IMISCL) = at(c, stl::ITHETA); }

const common::CommonBlock& misscaled_block() {
  static const common::CommonBlock block = [] {
    const common::CommonBlock& stl = stl::table();
    std::vector<common::CellSpec> specs(stl.cells().begin(), stl.cells().end());
    specs.insert(specs.end(), stl.aliases().begin(), stl.aliases().end());
    common::CellSpec monitor;
    monitor.name = IMISCL.name;
    monitor.cell = kMonitorCell;
    monitor.scale_num = 46080;
    monitor.unit = "deg";
    monitor.description = "pitch attitude at a scale too fine for it (test fixture)";
    monitor.info = &IMISCL;
    specs.push_back(monitor);
    return common::CommonBlock("STL-MISSCALED", stl.size(), std::move(specs), stl.plan());
  }();
  return block;
}

}  // namespace

const Program& misscaled_program() {
  static const Program p = [] {
    Program program = stoland::program();
    program.name = "STOLAND with PITMIS";
    program.block = &misscaled_block();
    RoutineSpec r;
    r.name = "PITMIS";
    r.description = "pitch attitude monitor, mis-scaled";
    r.inputs = {cells(stl::ITHETA, -10, 10)};
    r.outputs = {cells(IMISCL)};
    r.floating = &pitmis_float;
    r.fixed = SHARP_FIXED_FORM(pitmis);
    r.fixed_source = "tests/harness/fixtures.cpp";
    program.routines.push_back(r);
    program.frame.push_back("PITMIS");
    program.executive = {};
    return program;
  }();
  return p;
}

const Program& undeclared_output_program() {
  static const Program p = [] {
    Program program = stoland::program();
    for (RoutineSpec& r : program.routines)
      if (r.name == "LATINT") r.outputs.clear();
    return program;
  }();
  return p;
}

const ConfigRun& config(const RunResult& r, const std::string& name) {
  const auto it = std::find_if(r.configs.begin(), r.configs.end(), [&](const ConfigRun& c) { return c.name == name; });
  REQUIRE(it != r.configs.end());
  return *it;
}

ConfigRun& config(RunResult& r, const std::string& name) {
  return const_cast<ConfigRun&>(config(static_cast<const RunResult&>(r), name));
}

std::size_t column(const RunResult& r, const std::string& cell) {
  const auto it = std::find(r.cell_names.begin(), r.cell_names.end(), cell);
  REQUIRE(it != r.cell_names.end());
  return static_cast<std::size_t>(it - r.cell_names.begin());
}

std::string scenario_fault(const std::string& text) {
  try {
    parse_scenario(text, "s.toml");
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace sharp::harness::fixtures
