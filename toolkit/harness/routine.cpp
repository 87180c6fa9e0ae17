#include "harness/routine.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "harness/cells.hpp"
#include "support/error.hpp"

namespace sharp::harness {

bool RoutineSpec::has(Form form) const {
  switch (form) {
    case Form::floating: return floating != nullptr;
    case Form::fixed: return fixed.untraced != nullptr;
    case Form::emulated: return !listing.empty();
  }
  return false;
}

const RoutineSpec* Program::find(std::string_view routine_name) const {
  const auto it = std::find_if(routines.begin(), routines.end(),
                               [&](const RoutineSpec& r) { return r.name == routine_name; });
  return it == routines.end() ? nullptr : &*it;
}

const RoutineSpec& Program::routine(std::string_view routine_name) const {
  if (const RoutineSpec* r = find(routine_name)) return *r;
  std::string known;
  for (const RoutineSpec& r : routines) known += (known.empty() ? "" : ", ") + std::string(r.name);
  throw Error(fmt::format("{} has no routine {} (its routines: {})", name, routine_name, known));
}

std::vector<int> Program::cells() const {
  std::set<int> all;
  for (const RoutineSpec& r : routines)
    for (const auto* list : {&r.inputs, &r.outputs, &r.state})
      for (const CellRange& range : *list)
        for (int i = 0; i < range.count; ++i) all.insert(range.first + i);
  return {all.begin(), all.end()};
}

const Tolerance* Program::tolerance(int cell) const {
  const std::vector<const Tolerance*> all = tolerances(cell);
  return all.empty() ? nullptr : all.front();
}

std::vector<const Tolerance*> Program::tolerances(int cell) const {
  std::vector<const Tolerance*> out;
  for (const RoutineSpec& r : routines)
    for (const Tolerance& t : r.tolerances)
      if (find_cell(*block, t.cell) == cell) out.push_back(&t);
  return out;
}

}  // namespace sharp::harness
