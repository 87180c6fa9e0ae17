// Any scenario text is a campaign or a SourceError with a position inside the text, never a crash;
// and a campaign read draws, run after run, values inside its bounds that leave the scenario one that
// reads again (what the checks before the first run promise).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/scenario.hpp"
#include "montecarlo/spec.hpp"

namespace {

namespace mc = sharp::montecarlo;

[[noreturn]] void fault(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

// The STL block's names from its tables (avionics-fixed/stl_*.def, the list CMake globs into
// stl_tables.inc) without the NEWFI types, which clang 14 cannot build: a cell, an array and its
// elements NAME(i), an alias. The bare names of the report's B-3 directory (no description) stand in
// for the cells no routine reads or writes, so that a transition of an unrecorded cell is reachable.
class FuzzCells {
 public:
  FuzzCells() {
    struct Alias {
      std::string name, label, target;
      int index;
    };
    std::vector<Alias> aliases;
#define STL_CELL(NAME, LABEL, CELL, NUM, DEN, UNIT, ADDRESS, DESCRIPTION, EVIDENCE) \
  add(#NAME, #LABEL, CELL, 1, std::string_view(DESCRIPTION).empty());
#define STL_ARRAY(NAME, LABEL, FIRST, COUNT, NUM, DEN, UNIT, ADDRESS, DESCRIPTION, EVIDENCE) \
  add(#NAME, #LABEL, FIRST, COUNT, false);
#define STL_ALIAS(NAME, LABEL, TARGET, INDEX, ADDRESS, EVIDENCE) aliases.push_back({#NAME, #LABEL, #TARGET, INDEX});
#include "stl_tables.inc"
#undef STL_ALIAS
#undef STL_ARRAY
#undef STL_CELL
    for (const Alias& a : aliases) {
      const auto target = names_.find(a.target);
      if (target == names_.end()) continue;
      names_[a.name] = names_[a.label] = target->second + (a.index > 0 ? a.index - 1 : 0);
    }
  }
  mc::ProgramCells view() const {
    return {[this](std::string_view name) -> std::optional<int> {
              const auto it = names_.find(std::string(name));
              if (it == names_.end()) return std::nullopt;
              return it->second;
            },
            recorded_};
  }

 private:
  void add(const std::string& name, const std::string& label, int first, int count, bool unrecorded) {
    names_[name] = first;
    names_[label] = first;
    for (int i = 0; i < count; ++i) {
      if (count > 1) names_[name + "(" + std::to_string(i + 1) + ")"] = first + i;
      if (!unrecorded) recorded_.push_back(first + i);
    }
  }
  std::map<std::string, int> names_;
  std::vector<int> recorded_;
};

void check_place(const sharp::SourceError& e) {
  if (e.pos().line < 1 || e.pos().column < 1) fault(std::string("no place: ") + e.what());  // every fault has its place
}

// Three runs' draws: each inside its dispersion's bounds, and the scenario they make reads again.
void check_draws(const mc::Spec& spec, const sharp::harness::Scenario& scenario) {
  for (std::uint64_t run = 0; run < 3; ++run) {
    const std::vector<double> drawn = mc::draw(spec, sharp::random::derive(sharp::random::Seed{spec.seed}, run));
    sharp::harness::Scenario dispersed = scenario;
    for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
      const mc::Dispersion& d = spec.dispersions[i];
      const bool inside = d.distribution == mc::Distribution::choice
                              ? drawn[i] >= 0 && drawn[i] < static_cast<double>(d.values.size())
                              : std::isfinite(drawn[i]) && drawn[i] >= d.min && drawn[i] <= d.max;
      if (!inside) fault(d.target + " drew " + std::to_string(drawn[i]) + ", outside its bounds");
      (void)mc::drawn_text(d, drawn[i]);
      if (mc::dispersed_cell(d).empty()) mc::apply_to_scenario(d, drawn[i], dispersed);
    }
    const std::string written = sharp::harness::write_scenario(dispersed);
    try {
      (void)sharp::harness::parse_scenario(written, "dispersed.toml");
    } catch (const sharp::SourceError& e) {
      fault("a run's dispersed scenario:\n" + written + "\ndoes not read: " + e.what());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const FuzzCells cells;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sharp::harness::Scenario scenario;
  mc::Spec spec;
  try {
    scenario = sharp::harness::parse_scenario(text, "fuzz.toml");
    spec = mc::parse_spec(text, "fuzz.toml", scenario, cells.view());
  } catch (const sharp::SourceError& e) {
    check_place(e);
    return 0;
  }
  check_draws(spec, scenario);
  return 0;
}
