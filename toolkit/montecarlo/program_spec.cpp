// What of the [montecarlo] table needs the whole program (harness::Program and its common block):
// kept apart from spec.cpp, the reader, which sees the program through ProgramCells only.
#include "harness/cells.hpp"
#include "harness/routine.hpp"
#include "montecarlo/spec.hpp"

namespace sharp::montecarlo {

ProgramCells program_cells(const harness::Program& program) {
  return {[block = program.block](std::string_view name) { return harness::find_cell(*block, name); }, program.cells()};
}

Spec parse_spec(std::string_view text, const std::filesystem::path& file, const harness::Scenario& scenario,
                const harness::Program& program) {
  return parse_spec(text, file, scenario, program_cells(program));
}

void apply(const Spec& spec, const std::vector<double>& drawn, const harness::Program& program,
           harness::Scenario& scenario) {
  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    const Dispersion& d = spec.dispersions[i];
    const std::string cell(dispersed_cell(d));
    if (cell.empty()) {
      apply_to_scenario(d, drawn[i], scenario);
      continue;
    }
    // Offset from the value the run would set: the scenario's [stl], or else BLOCK DATA.
    const int number = *harness::find_cell(*program.block, cell);
    double base = 0;
    for (const auto& [c, v] : program.block_data)
      if (c == number) base = v;
    for (const harness::CellValue& c : scenario.cells)
      if (c.cell == cell) base = c.value;
    scenario.cells.push_back({cell, base + drawn[i], d.pos});
  }
}

}  // namespace sharp::montecarlo
