#include "harness/budget.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "asm/assembler.hpp"
#include "asm/calls.hpp"
#include "common/common_block.hpp"
#include "emu/machine.hpp"
#include "harness/run.hpp"
#include "support/error.hpp"

namespace sharp::harness {

namespace {

using nlohmann::json;

// The estimate's error in percent of the measured figure; null where nothing was measured.
json error_pct(double estimate, double measured) {
  if (!(measured > 0)) return nullptr;
  return 100.0 * (estimate - measured) / measured;
}

json per_call(const TimeStats& t) { return {{"mean", t.mean_us()}, {"worst", t.max_us}}; }

// The words one call of the routine can reach: its entry routine's and, through their RJPs and
// IRJPs (assembler::call_target), those of the routines it calls.
struct Reached {
  image::WordCounts words;
  std::vector<std::string> routines;
};

Reached listed_words(const RoutineSpec& r, const EmulatedProgram& e) {
  const image::Image& image = e.image;
  const auto it = std::find_if(image.routines.begin(), image.routines.end(),
                               [&](const image::Routine& x) { return x.name == r.entry_label(); });
  if (it == image.routines.end()) throw Error(fmt::format("{}: the listing has no ROUTINE {}", r.name, r.entry_label()));
  Reached out;
  std::vector<const image::Routine*> todo{&*it};
  std::set<const image::Routine*> seen{&*it};
  while (!todo.empty()) {
    const image::Routine& routine = *todo.back();
    todo.pop_back();
    out.routines.push_back(routine.name);
    out.words.code += routine.code_words;
    out.words.constant += routine.constant_words;
    out.words.data += routine.data_words;
    for (auto w = image.words.lower_bound(routine.entry); w != image.words.end() && w->first <= routine.last; ++w) {
      const std::optional<std::uint32_t> target = assembler::call_target(image, w->first, e.machine);
      if (!target) continue;
      const image::Routine* callee = image.routine_at(*target);
      if (callee && seen.insert(callee).second) todo.push_back(callee);
    }
  }
  return out;
}

std::string percent(const json& p) { return p.is_null() ? std::string("-") : fmt::format("{:+.0f} %", p.get<double>()); }

// One routine's row of the estimate-vs-measured table.
std::string stage_row(const std::string& name, const json& b) {
  const json& core = b.at("code_words");
  const json& t = b.at("time_us");
  return fmt::format("| {} | {} | {} | {} | {} | {:.1f} | {:.1f} | {} | {:.0f} | {:.0f} | {} |\n", name,
                     b.at("calls").get<std::uint64_t>(), core.at("estimate").get<std::uint64_t>(),
                     core.at("measured").get<std::uint64_t>(), percent(core.at("error_pct")),
                     t.at("estimate").at("mean").get<double>(), t.at("measured").at("mean").get<double>(),
                     percent(t.at("error_pct").at("mean")), t.at("estimate").at("worst").get<double>(),
                     t.at("measured").at("worst").get<double>(), percent(t.at("error_pct").at("worst")));
}

constexpr const char* kStageHeader =
    "| routine | calls | code words: NEWFI estimate | listing | error | µs per call, mean: estimate | "
    "measured | error | worst: estimate | measured | error |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|\n";

// The mean and largest magnitude of the errors in `key` over the table's routines.
json accuracy(const json& rows, const json::json_pointer& key) {
  double sum = 0, most = 0;
  std::size_t n = 0;
  for (const json& r : rows) {
    const json& e = r.at(key);
    if (e.is_null()) continue;
    sum += std::fabs(e.get<double>());
    most = std::max(most, std::fabs(e.get<double>()));
    ++n;
  }
  return {{"routines", n}, {"mean_abs_error_pct", n ? sum / static_cast<double>(n) : 0.0}, {"max_abs_error_pct", most}};
}

// ---- the program's budget

// Assembles the program for `machine` and loads it as the emulator would: what does not fit is an
// error, as is a configuration the emulator cannot run (its own message).
std::shared_ptr<const EmulatedProgram> fitted(const Program& p, const isa::MachineConfig& machine) {
  emu::Machine emulator(machine);
  const std::string where = fmt::format("the {} program does not fit a memory of {} words in banks of {}", p.name,
                                        machine.memory_words, machine.bank_words);
  try {
    std::shared_ptr<const EmulatedProgram> e = assemble(p, machine);
    emulator.load(e->image);
    for (const common::CellSpec& s : p.block->cells())
      if (s.address + static_cast<std::uint32_t>(s.count) > machine.memory_words)
        throw Error(fmt::format("STL common {} is at {:06o}, beyond the memory", s.name, s.address));
    return e;
  } catch (const assembler::AssemblyError& e) {
    // One fault says why; the rest are the same fault at every other line.
    const auto& d = e.diagnostics();
    if (d.size() < 2) throw Error(fmt::format("{}: {}", where, e.what()));
    throw Error(fmt::format("{}: {} (and {} more faults)", where, d.front().what(), d.size() - 1));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", where, e.what()));
  }
}

struct BankUse {
  std::uint32_t program = 0, constants = 0, data = 0, common = 0;
  std::uint32_t used() const { return program + constants + data + common; }
};

json bank_json(const std::string& name, const BankUse& u, std::uint32_t capacity) {
  return {{"bank", name},       {"program", u.program}, {"constants", u.constants}, {"data", u.data},
          {"common", u.common}, {"used", u.used()},     {"capacity", capacity},     {"free", capacity - u.used()}};
}

// Words by bank: the listing's code, constants and local data, and the STL common block.
json core(const Program& p, const EmulatedProgram& e) {
  const std::uint32_t bank_words = e.machine.bank_words;
  std::map<std::uint32_t, BankUse> banks;
  std::set<std::uint32_t> common;
  for (const common::CellSpec& s : p.block->cells())
    for (int i = 0; i < s.count; ++i) common.insert(s.address + static_cast<std::uint32_t>(i));
  for (std::uint32_t a : common) ++banks[a / bank_words].common;
  for (const auto& [address, w] : e.image.words) {
    (void)w;
    if (common.count(address)) continue;
    BankUse& u = banks[address / bank_words];
    const auto k = e.image.kinds.find(address);
    if (k == e.image.kinds.end()) ++u.program;
    else if (k->second == image::WordKind::constant) ++u.constants;
    else ++u.data;
  }
  json list = json::array();
  BankUse total;
  for (const auto& [b, u] : banks) {
    list.push_back(bank_json(fmt::format("{:o}", b), u, bank_words));
    total.program += u.program;
    total.constants += u.constants;
    total.data += u.data;
    total.common += u.common;
  }
  return {{"banks", list}, {"total", bank_json("memory", total, e.machine.memory_words)}};
}

// The scenario flown all-1819A on `machine`: the frame times, or why a frame did not finish.
json frames_at(const Program& p, const Scenario& s, const isa::MachineConfig& machine) {
  Scenario one = s;
  one.configs = {Configuration::uniform(Form::emulated)};
  one.mode = CompareMode::independent;
  one.flying.clear();
  one.tracing = Tracing::off;
  RunOptions options;
  options.record = false;
  options.machine = machine;
  json row = {{"cycle_us", machine.cycle_micros}};
  try {
    const RunResult r = run(p, one, options);
    const TimeStats& t = r.configs.front().avionics->frame_time();
    const double margin = emu::kFrameMicros - t.max_us;
    row.update({{"frames", t.calls},
                {"mean_us", t.mean_us()},
                {"worst_us", t.max_us},
                {"worst_frame", t.worst_frame},
                {"worst_time_s", (static_cast<double>(t.worst_frame) - s.ic_frames) * r.frame_s},
                {"margin_us", margin},
                {"margin_pct", 100.0 * margin / emu::kFrameMicros},
                {"fits", margin >= 0},
                {"error", nullptr}});
  } catch (const Error& e) {
    row.update({{"frames", 0}, {"fits", false}, {"error", e.what()}});
  }
  return row;
}

}  // namespace

InstructionCounts instruction_counts(const fixed::Context& context) {
  InstructionCounts n{};
  const auto& table = isa::table();
  for (const fixed::Context::RoutineCounts& r : context.routines())
    for (std::size_t i = 0; i < table.size(); ++i) n[i] += r.counts.count(table[i]);
  return n;
}

void CoreEstimate::add_call(const InstructionCounts& before, const InstructionCounts& after) {
  for (std::size_t i = 0; i < most_.size(); ++i) most_[i] = std::max(most_[i], after[i] - before[i]);
  ++calls_;
}

std::uint64_t CoreEstimate::words() const {
  std::uint64_t n = 0;
  for (std::uint64_t m : most_) n += m;
  return n;
}

nlohmann::json stage_report(const RoutineSpec& routine, const StageFigures& f, const EmulatedProgram& emulated) {
  const Reached listed = listed_words(routine, emulated);
  const auto estimate = static_cast<double>(f.core.words());
  return {{"cycle_us", emulated.machine.cycle_micros},
          {"calls", f.measured.calls},
          {"code_words",
           {{"estimate", f.core.words()},
            {"measured", listed.words.code},
            {"error_pct", error_pct(estimate, listed.words.code)},
            {"listing",
             {{"routines", listed.routines},
              {"code", listed.words.code},
              {"constant", listed.words.constant},
              {"data", listed.words.data},
              {"total", listed.words.total()}}}}},
          {"time_us",
           {{"estimate", per_call(f.estimated)},
            {"measured", per_call(f.measured)},
            {"error_pct",
             {{"mean", error_pct(f.estimated.mean_us(), f.measured.mean_us())},
              {"worst", error_pct(f.estimated.max_us, f.measured.max_us)}}}}}};
}

std::string stage_markdown(const nlohmann::json& routines) {
  std::string md = kStageHeader;
  for (const json& r : routines)
    if (r.contains("budget") && !r.at("budget").is_null()) md += stage_row(r.at("name").get<std::string>(), r.at("budget"));
  return md;
}

nlohmann::json routine_budget(const nlohmann::json& equivalence) {
  json rows = json::array();
  double cycle = isa::kReferenceCycleMicros;
  for (const json& r : equivalence.at("routines")) {
    if (r.at("budget").is_null()) continue;
    json row = r.at("budget");
    cycle = row.at("cycle_us").get<double>();
    row.erase("cycle_us");
    row["name"] = r.at("name");
    rows.push_back(std::move(row));
  }
  return {{"tool", "sharp"},
          {"report", "routine-budget"},
          {"program", equivalence.at("program")},
          {"seed", equivalence.at("seed")},
          {"random_vectors", equivalence.at("random_vectors")},
          {"cycle_us", cycle},
          {"routines", rows},
          {"accuracy",
           {{"code_words", accuracy(rows, json::json_pointer("/code_words/error_pct"))},
            {"time_mean", accuracy(rows, json::json_pointer("/time_us/error_pct/mean"))},
            {"time_worst", accuracy(rows, json::json_pointer("/time_us/error_pct/worst"))}}}};
}

std::string routine_budget_markdown(const nlohmann::json& doc) {
  std::string md = fmt::format(
      "# NEWFI estimate against the 1819A listing: {}\n\nPer routine, on the equivalence vectors (seed {}, {} random "
      "per routine, with the edges), at a {} µs memory cycle.\n\n",
      doc.at("program").get<std::string>(), doc.at("seed").get<std::uint64_t>(),
      doc.at("random_vectors").get<std::size_t>(), doc.at("cycle_us").get<double>());
  md += kStageHeader;
  for (const json& r : doc.at("routines")) md += stage_row(r.at("name").get<std::string>(), r);
  const json& a = doc.at("accuracy");
  const auto line = [&](const char* key, const char* what) {
    return fmt::format("- {}: mean |error| {:.1f} %, largest {:.1f} % ({} routines)\n", what,
                       a.at(key).at("mean_abs_error_pct").get<double>(), a.at(key).at("max_abs_error_pct").get<double>(),
                       a.at(key).at("routines").get<std::size_t>());
  };
  md += "\nAccuracy of the estimate:\n\n";
  md += line("code_words", "code words");
  md += line("time_mean", "mean time per call");
  md += line("time_worst", "worst time per call");
  return md;
}

nlohmann::json program_budget(const Program& program, const Scenario& scenario, const BudgetOptions& options) {
  const std::shared_ptr<const EmulatedProgram> emulated = fitted(program, options.machine);
  std::vector<double> cycles = options.cycles_us;
  if (cycles.empty()) cycles.push_back(options.machine.cycle_micros);
  json frames = json::array();
  bool fits = true;
  for (double c : cycles) {
    if (!(c > 0) || !std::isfinite(c)) throw Error(fmt::format("memory cycle {} µs is not a positive time", c));
    isa::MachineConfig machine = options.machine;
    machine.cycle_micros = c;
    frames.push_back(frames_at(program, scenario, machine));
    fits = fits && frames.back().at("fits").get<bool>();
  }
  const isa::MachineConfig& m = options.machine;
  return {{"tool", "sharp"},
          {"report", "budget"},
          {"program", program.name},
          {"scenario", {{"name", scenario.name}, {"file", scenario.file.generic_string()}}},
          {"machine", {{"memory_words", m.memory_words}, {"bank_words", m.bank_words}, {"banks", m.banks()}}},
          {"core", core(program, *emulated)},
          {"frame_budget_us", emu::kFrameMicros},
          {"frames", frames},
          {"fits", fits}};
}

std::string program_budget_markdown(const nlohmann::json& doc) {
  const json& m = doc.at("machine");
  std::string md = fmt::format("# Budget: {}, scenario {}\n\nMemory of {} words in {} banks of {}.\n\n## Core (words)\n\n",
                               doc.at("program").get<std::string>(), doc.at("scenario").at("name").get<std::string>(),
                               m.at("memory_words").get<std::uint32_t>(), m.at("banks").get<std::uint32_t>(),
                               m.at("bank_words").get<std::uint32_t>());
  md += "| bank | program | constants | data | STL common | used | capacity | free |\n|---|---|---|---|---|---|---|---|\n";
  const auto row = [](const json& b) {
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", b.at("bank").get<std::string>(),
                       b.at("program").get<std::uint32_t>(), b.at("constants").get<std::uint32_t>(),
                       b.at("data").get<std::uint32_t>(), b.at("common").get<std::uint32_t>(),
                       b.at("used").get<std::uint32_t>(), b.at("capacity").get<std::uint32_t>(),
                       b.at("free").get<std::uint32_t>());
  };
  for (const json& b : doc.at("core").at("banks")) md += row(b);
  md += row(doc.at("core").at("total"));
  const double budget = doc.at("frame_budget_us").get<double>();
  md += fmt::format("\n## Frame time (the 1819A program flown all-1819A, against the {:.0f} ms frame)\n\n", budget / 1000);
  md += "| memory cycle µs | frames | mean frame µs | worst frame µs | worst at | margin µs | margin |\n|---|---|---|---|---|---|---|\n";
  std::string sentences;
  for (const json& f : doc.at("frames")) {
    const double cycle = f.at("cycle_us").get<double>();
    if (!f.at("error").is_null()) {
      md += fmt::format("| {:g} | - | - | - | - | - | does not finish |\n", cycle);
      sentences += fmt::format("At a {:g} µs cycle the program does not keep to the frame: {}\n", cycle,
                               f.at("error").get<std::string>());
      continue;
    }
    md += fmt::format("| {:g} | {} | {:.0f} | {:.0f} | frame {} ({:.2f} s) | {:.0f} | {:.1f} % |\n", cycle,
                      f.at("frames").get<std::uint64_t>(), f.at("mean_us").get<double>(), f.at("worst_us").get<double>(),
                      f.at("worst_frame").get<std::uint64_t>(), f.at("worst_time_s").get<double>(),
                      f.at("margin_us").get<double>(), f.at("margin_pct").get<double>());
    sentences += fmt::format("At a {:g} µs cycle the worst frame is {:.0f} µs (margin {:.0f} µs, {:.1f} % of the frame){}.\n",
                             cycle, f.at("worst_us").get<double>(), f.at("margin_us").get<double>(),
                             f.at("margin_pct").get<double>(), f.at("fits").get<bool>() ? "" : ": OVERRUN");
  }
  return md + "\n" + sentences;
}

}  // namespace sharp::harness
