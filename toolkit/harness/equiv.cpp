#include "harness/equiv.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "common/common_block.hpp"
#include "harness/avionics.hpp"
#include "harness/budget.hpp"
#include "harness/cells.hpp"
#include "harness/run.hpp"
#include "random/random.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

using nlohmann::json;

std::vector<int> named_cells(const RoutineSpec& r) {
  std::set<int> cells;
  for (const auto* list : {&r.inputs, &r.outputs, &r.state})
    for (const CellRange& c : *list)
      for (int i = 0; i < c.count; ++i) cells.insert(c.first + i);
  return {cells.begin(), cells.end()};
}

std::vector<int> written_cells(const RoutineSpec& r) {
  std::set<int> cells;
  for (const auto* list : {&r.outputs, &r.state})
    for (const CellRange& c : *list)
      for (int i = 0; i < c.count; ++i) cells.insert(c.first + i);
  return {cells.begin(), cells.end()};
}

std::string octal(word::Word w) { return fmt::format("{:06o}", w.bits()); }

// The routine alone, in one form, as the executive would run it.
class Trial {
 public:
  Trial(const Program& program, const RoutineSpec& routine, Form form, std::shared_ptr<const EmulatedProgram> emulated)
      : single_(program) {
    single_.frame = {routine.name};
    single_.executive = {};
    avionics_ = std::make_unique<Avionics>(single_, Configuration::uniform(form), std::move(emulated), Tracing::record);
    for (const auto& [cell, value] : program.block_data) avionics_->set(cell, value);
  }
  Avionics& avionics() { return *avionics_; }

 private:
  Program single_;
  std::unique_ptr<Avionics> avionics_;
};

struct Outcome {
  std::map<int, word::Word> words;   // the written cells
  std::map<int, double> physical;
  std::uint64_t overflows = 0;
  std::vector<int> undeclared;       // cells written that the routine does not declare
};

class Checker {
 public:
  Checker(const Program& program, const RoutineSpec& routine, std::shared_ptr<const EmulatedProgram> emulated)
      : program_(program), routine_(routine), emulated_(emulated),
        named_(named_cells(routine)), written_(written_cells(routine)) {
    for (const common::CellSpec& s : program.block->cells())
      for (int i = 0; i < s.count; ++i) block_cells_.push_back(s.cell + i);
    for (Form f : kForms)
      if (routine.has(f)) trials_[f] = std::make_unique<Trial>(program, routine, f, emulated);
  }

  Outcome run(Form form, const InputVector& v) {
    Avionics& a = trials_.at(form)->avionics();
    for (const auto& [cell, w] : v.cells) a.set_word(cell, w);
    const std::vector<std::uint32_t> before = memory(a);
    const std::uint64_t overflows = a.overflow_count();
    const InstructionCounts counted = form == Form::fixed ? instruction_counts(a.newfi_context()) : InstructionCounts{};
    a.frame();
    if (form == Form::fixed) core_.add_call(counted, instruction_counts(a.newfi_context()));
    Outcome o;
    o.overflows = a.overflow_count() - overflows;
    for (int c : written_) {
      o.words[c] = a.word(c);
      o.physical[c] = a.get(c);
    }
    const std::vector<std::uint32_t> after = memory(a);
    for (std::size_t i = 0; i < block_cells_.size(); ++i)
      if (before[i] != after[i] && !std::binary_search(named_.begin(), named_.end(), block_cells_[i]))
        o.undeclared.push_back(block_cells_[i]);
    return o;
  }

  bool has(Form f) const { return trials_.count(f) != 0; }
  // The NEWFI estimate and the listing's figures over the calls so far (both forms ran them).
  StageFigures stage_figures() const {
    return {core_, avionics(Form::fixed).frame_time(), avionics(Form::emulated).frame_time()};
  }
  const Avionics& avionics(Form f) const { return trials_.at(f)->avionics(); }
  const std::vector<int>& written() const { return written_; }

  // Float against fixed in `cell`: the routine's declared tolerance where it is larger than the default.
  double tolerance_lsb(int cell, double default_lsb) const {
    double lsb = default_lsb;
    for (const Tolerance& t : routine_.tolerances)
      if (find_cell(*program_.block, t.cell) == cell) lsb = std::max(lsb, t.lsb);
    return lsb;
  }

  // The exception that explains fixed and 1819A differing in `cell` after the fixed form's run.
  const Exception* explained(int cell, const Outcome& fixed_outcome, const InputVector& v) const {
    std::vector<word::Word> after(program_.block->size());
    for (const auto& [c, w] : v.cells) after[static_cast<std::size_t>(c) - 1] = w;
    for (const auto& [c, w] : fixed_outcome.words) after[static_cast<std::size_t>(c) - 1] = w;
    for (const Exception& e : routine_.exceptions) {
      const bool pair = (e.a == Form::fixed && e.b == Form::emulated) || (e.a == Form::emulated && e.b == Form::fixed);
      if (pair && find_cell(*program_.block, e.cell) == cell && e.applies && e.applies(after)) return &e;
    }
    return nullptr;
  }

 private:
  // The words of every cell of the block: from emulator memory for the 1819A form, so that a store
  // the routine does not declare is seen even though the executive would not copy it back.
  std::vector<std::uint32_t> memory(const Avionics& a) const {
    std::vector<std::uint32_t> s;
    s.reserve(block_cells_.size());
    const bool emulated = a.uses(Form::emulated);
    for (int c : block_cells_)
      s.push_back(emulated ? a.machine()->read(emulated_->address[static_cast<std::size_t>(c)]).bits() : a.word(c).bits());
    return s;
  }

  const Program& program_;
  const RoutineSpec& routine_;
  std::shared_ptr<const EmulatedProgram> emulated_;
  std::vector<int> named_;
  std::vector<int> written_;
  std::vector<int> block_cells_;
  std::map<Form, std::unique_ptr<Trial>> trials_;
  CoreEstimate core_;
};

double default_value(const Program& p, int cell) {
  for (const auto& [c, v] : p.block_data)
    if (c == cell) return v;
  return 0;
}

// Random vectors: uniform over each cell's interval (a discrete draws -1 or 0), the default value
// where the routine gives no interval; then the edges: every interval's ends, one cell at a time.
std::vector<InputVector> generated_vectors(const Program& p, const RoutineSpec& r, const EquivOptions& o) {
  const common::CommonBlock& block = *p.block;
  random::Stream stream(random::Seed{o.seed}, random::stream_id("equiv", std::hash<std::string_view>{}(r.name)));
  struct Draw {
    int cell;
    double low, high;
    bool discrete;
  };
  std::vector<Draw> draws;
  for (const auto* list : {&r.inputs, &r.state, &r.outputs})
    for (const CellRange& c : *list)
      for (int i = 0; i < c.count; ++i) {
        const common::CellSpec* spec = block.covering(c.first + i);
        draws.push_back({c.first + i, c.low, c.high, spec && spec->unit == "discrete"});
      }
  const auto base = [&] {
    InputVector v;
    for (const Draw& d : draws) v.cells.emplace_back(d.cell, block.to_word(d.cell, default_value(p, d.cell)));
    return v;
  };
  std::vector<InputVector> out;
  for (std::size_t n = 0; n < o.random_vectors; ++n) {
    InputVector v = base();
    v.origin = fmt::format("random {}", n);
    for (std::size_t i = 0; i < draws.size(); ++i) {
      const Draw& d = draws[i];
      if (d.low == d.high) continue;
      const double u = stream.uniform();
      const double value = d.discrete ? (u < 0.5 ? d.low : d.high) : d.low + (d.high - d.low) * u;
      v.cells[i].second = block.to_word(d.cell, value);
    }
    out.push_back(std::move(v));
  }
  for (std::size_t i = 0; i < draws.size(); ++i) {
    if (draws[i].low == draws[i].high) continue;
    for (const auto& [end, value] : {std::pair{"low", draws[i].low}, std::pair{"high", draws[i].high}}) {
      InputVector v = base();
      v.origin = fmt::format("edge {} {}", cell_name(block, draws[i].cell), end);
      v.cells[i].second = block.to_word(draws[i].cell, value);
      out.push_back(std::move(v));
    }
  }
  return out;
}

// The routine's cells as an all-fixed closed loop gives them to it, at evenly spaced frames.
std::vector<InputVector> recorded_vectors(const Program& p, const RoutineSpec& r, const Scenario& s, std::size_t n) {
  Scenario fixed = s;
  fixed.configs = {Configuration::uniform(Form::fixed)};
  fixed.mode = CompareMode::independent;
  const std::vector<int> cells = named_cells(r);
  std::vector<InputVector> all;
  RunOptions options;
  options.record = false;
  options.observer = [&](const RoutineSpec& routine, std::span<const word::Word> block) {
    if (&routine != &r && routine.name != r.name) return;
    InputVector v;
    v.origin = fmt::format("recorded {} frame {}", s.name, all.size());
    for (int c : cells) v.cells.emplace_back(c, block[static_cast<std::size_t>(c) - 1]);
    all.push_back(std::move(v));
  };
  run(p, fixed, options);
  if (all.size() <= n) return all;
  std::vector<InputVector> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(std::move(all[i * all.size() / n]));
  return out;
}

json words_json(const common::CommonBlock& block, const std::map<int, word::Word>& words) {
  json j = json::object();
  for (const auto& [c, w] : words) j[cell_name(block, c)] = octal(w);
  return j;
}

struct Kept {
  double score;
  json vector;
};

std::vector<InputVector> all_vectors(const Program& p, const RoutineSpec& r, const EquivOptions& o) {
  std::vector<InputVector> vectors = generated_vectors(p, r, o);
  for (const Scenario& s : o.recorded) {
    std::vector<InputVector> rec = recorded_vectors(p, r, s, o.recorded_per_scenario);
    vectors.insert(vectors.end(), std::make_move_iterator(rec.begin()), std::make_move_iterator(rec.end()));
  }
  return vectors;
}

json check_routine(const Program& p, const RoutineSpec& r, const EquivOptions& o,
                   const std::shared_ptr<const EmulatedProgram>& emulated, const std::vector<InputVector>& vectors) {
  const common::CommonBlock& block = *p.block;
  Checker checker(p, r, emulated);
  std::uint64_t mismatches = 0, explained = 0, beyond = 0;
  std::map<Form, std::uint64_t> overflows;
  std::set<std::string> exceptions_used;
  std::map<std::string, std::string> undeclared;  // cell -> form
  double max_lsb = 0;
  std::vector<Kept> worst_float, failures;
  for (const InputVector& v : vectors) {
    std::map<Form, Outcome> out;
    for (Form f : kForms)
      if (checker.has(f)) out[f] = checker.run(f, v);
    for (const auto& [f, outcome] : out) {
      overflows[f] += outcome.overflows;
      for (int c : outcome.undeclared) undeclared.emplace(cell_name(block, c), std::string(form_name(f)));
    }
    const auto vector_json = [&](double score) {
      json inputs = json::object();
      for (const auto& [c, w] : v.cells) inputs[cell_name(block, c)] = octal(w);
      json j = {{"origin", v.origin}, {"inputs", inputs}, {"score_lsb", score}};
      for (const auto& [f, outcome] : out) j[std::string(form_name(f))] = words_json(block, outcome.words);
      return j;
    };
    bool failed = false;
    if (out.count(Form::fixed) && out.count(Form::emulated)) {
      for (int c : checker.written()) {
        if (out[Form::fixed].words[c].bits() == out[Form::emulated].words[c].bits()) continue;
        if (const Exception* e = checker.explained(c, out[Form::fixed], v)) {
          ++explained;
          exceptions_used.insert(std::string(e->why));
        } else {
          ++mismatches;
          failed = true;
        }
      }
    }
    if (out.count(Form::fixed) && out.count(Form::floating)) {
      double worst = 0;
      bool within = true;
      for (int c : checker.written()) {
        const common::CellSpec* spec = block.covering(c);
        const double lsb = spec ? spec->lsb() : 1.0;
        const double d = std::fabs(out[Form::floating].physical[c] - out[Form::fixed].physical[c]) / lsb;
        worst = std::max(worst, d);
        within = within && d <= checker.tolerance_lsb(c, o.float_tolerance_lsb);
      }
      max_lsb = std::max(max_lsb, worst);
      if (!within) {
        ++beyond;
        failed = true;
      }
      worst_float.push_back({worst, json()});
      worst_float.back().vector = vector_json(worst);
      std::sort(worst_float.begin(), worst_float.end(), [](const Kept& a, const Kept& b) { return a.score > b.score; });
      if (worst_float.size() > o.worst_kept) worst_float.pop_back();
    }
    if (failed && failures.size() < o.worst_kept) failures.push_back({0, vector_json(0)});
  }
  json worst = json::array();
  for (const Kept& k : failures) worst.push_back(k.vector);
  for (const Kept& k : worst_float) worst.push_back(k.vector);
  json undeclared_json = json::array();
  for (const auto& [cell, form] : undeclared) undeclared_json.push_back({{"cell", cell}, {"form", form}});
  json cycles = nullptr;
  if (checker.has(Form::emulated)) {
    const TimeStats& t = checker.avionics(Form::emulated).frame_time();
    cycles = {{"min_us", t.calls ? t.min_us : 0.0}, {"mean_us", t.mean_us()}, {"max_us", t.max_us}};
  }
  json budget = nullptr;
  if (checker.has(Form::emulated) && checker.has(Form::fixed)) budget = stage_report(r, checker.stage_figures(), *emulated);
  json forms = json::array();
  for (Form f : kForms)
    if (r.has(f)) forms.push_back(std::string(form_name(f)));
  const std::uint64_t total_overflows = overflows[Form::fixed] + overflows[Form::emulated] + overflows[Form::floating];
  const bool pass = mismatches == 0 && beyond == 0 && undeclared.empty() && total_overflows == 0;
  return {{"name", r.name},
          {"description", r.description},
          {"forms", forms},
          {"pass", pass},
          {"vectors", vectors.size()},
          {"fixed_vs_1819", {{"mismatches", mismatches}, {"explained", explained}, {"exceptions", exceptions_used}}},
          {"float_vs_fixed", {{"max_lsb", max_lsb}, {"tolerance_lsb", o.float_tolerance_lsb}, {"beyond", beyond}}},
          {"overflows",
           {{"fixed", overflows[Form::fixed]}, {"1819", overflows[Form::emulated]}, {"float", overflows[Form::floating]}}},
          {"undeclared_writes", undeclared_json},
          {"cycles_us", cycles},
          {"budget", budget},
          {"worst", worst}};
}

json document(const Program& p, const std::vector<const RoutineSpec*>& routines, const EquivOptions& o,
              const std::function<json(const RoutineSpec&, const std::shared_ptr<const EmulatedProgram>&)>& check) {
  const std::shared_ptr<const EmulatedProgram> emulated = assemble(p);
  json list = json::array();
  bool pass = true;
  for (const RoutineSpec* r : routines) {
    list.push_back(check(*r, emulated));
    pass = pass && list.back()["pass"].get<bool>();
  }
  json recorded = json::array();
  for (const Scenario& s : o.recorded) recorded.push_back(s.file.generic_string());
  return {{"tool", "sharp"},
          {"report", "equivalence"},
          {"program", p.name},
          {"seed", o.seed},
          {"random_vectors", o.random_vectors},
          {"recorded", recorded},
          {"routines", list},
          {"pass", pass}};
}

std::vector<const RoutineSpec*> select(const Program& p, const std::vector<std::string>& names) {
  std::vector<const RoutineSpec*> out;
  if (names.empty())
    for (const RoutineSpec& r : p.routines) out.push_back(&r);
  for (const std::string& n : names) out.push_back(&p.routine(n));
  return out;
}

}  // namespace

nlohmann::json equivalence(const Program& program, const std::vector<std::string>& routines, const EquivOptions& options) {
  return document(program, select(program, routines), options, [&](const RoutineSpec& r, const auto& emulated) {
    return check_routine(program, r, options, emulated, all_vectors(program, r, options));
  });
}

nlohmann::json replay(const Program& program, const nlohmann::json& doc, const EquivOptions& options) {
  std::vector<const RoutineSpec*> routines;
  std::map<std::string, std::vector<InputVector>> kept;
  for (const json& r : doc.at("routines")) {
    const RoutineSpec& spec = program.routine(r.at("name").get<std::string>());
    routines.push_back(&spec);
    for (const json& w : r.at("worst")) {
      InputVector v;
      v.origin = w.at("origin").get<std::string>();
      for (const auto& [name, bits] : w.at("inputs").items()) {
        const auto cell = find_cell(*program.block, name);
        if (!cell) throw Error(fmt::format("replay: {} has no cell {}", program.name, name));
        v.cells.emplace_back(*cell, word::Word::from_bits(static_cast<std::uint32_t>(std::stoul(bits.get<std::string>(), nullptr, 8))));
      }
      kept[std::string(spec.name)].push_back(std::move(v));
    }
  }
  EquivOptions only = options;
  only.random_vectors = 0;
  only.recorded.clear();
  return document(program, routines, only, [&](const RoutineSpec& r, const auto& emulated) {
    return check_routine(program, r, only, emulated, kept[std::string(r.name)]);
  });
}

std::string equivalence_markdown(const nlohmann::json& doc) {
  std::string md = fmt::format("# Equivalence test report: {}\n\nSeed {}, {} random vectors per routine", doc.at("program").get<std::string>(),
                               doc.at("seed").get<std::uint64_t>(), doc.at("random_vectors").get<std::size_t>());
  if (!doc.at("recorded").empty()) md += fmt::format(", recorded vectors from {}", doc.at("recorded").dump());
  md += fmt::format(". Verdict: **{}**.\n\n", doc.at("pass").get<bool>() ? "pass" : "FAIL");
  md += "| routine | forms | vectors | fixed vs 1819A | float vs fixed (max LSB / tol) | overflows f/1819/float | undeclared writes | 1819A µs min-max | verdict |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const json& r : doc.at("routines")) {
    std::string forms;
    for (const json& f : r.at("forms")) forms += (forms.empty() ? "" : ", ") + f.get<std::string>();
    const json& fx = r.at("fixed_vs_1819");
    const json& fl = r.at("float_vs_fixed");
    const json& ov = r.at("overflows");
    const json& cy = r.at("cycles_us");
    md += fmt::format("| {} | {} | {} | {} mismatches, {} explained | {:.3g} / {:.3g} | {}/{}/{} | {} | {} | {} |\n",
                      r.at("name").get<std::string>(), forms, r.at("vectors").get<std::size_t>(),
                      fx.at("mismatches").get<std::uint64_t>(), fx.at("explained").get<std::uint64_t>(),
                      fl.at("max_lsb").get<double>(), fl.at("tolerance_lsb").get<double>(),
                      ov.at("fixed").get<std::uint64_t>(), ov.at("1819").get<std::uint64_t>(),
                      ov.at("float").get<std::uint64_t>(), r.at("undeclared_writes").size(),
                      cy.is_null() ? std::string("-")
                                   : fmt::format("{:.0f}-{:.0f}", cy.at("min_us").get<double>(), cy.at("max_us").get<double>()),
                      r.at("pass").get<bool>() ? "pass" : "FAIL");
  }
  if (std::any_of(doc.at("routines").begin(), doc.at("routines").end(), [](const json& r) { return !r.at("budget").is_null(); }))
    md += "\n## NEWFI estimate against the 1819A listing (docs/budget.md)\n\n" + stage_markdown(doc.at("routines"));
  for (const json& r : doc.at("routines")) {
    for (const auto& e : r.at("fixed_vs_1819").at("exceptions"))
      md += fmt::format("\n{}: documented fixed-vs-1819A exception: {}\n", r.at("name").get<std::string>(), e.get<std::string>());
    if (r.at("worst").empty()) continue;
    md += fmt::format("\n## {}: worst vectors (octal words, reproducible with `sharp equiv --replay`)\n\n", r.at("name").get<std::string>());
    for (const json& w : r.at("worst")) md += fmt::format("- {} ({:.3g} LSB): inputs {}\n", w.at("origin").get<std::string>(), w.at("score_lsb").get<double>(), w.at("inputs").dump());
  }
  return md;
}

}  // namespace sharp::harness
